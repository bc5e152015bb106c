#!/usr/bin/env bash
# scripts/readme_report.sh — regenerates README's report picture and top findings table (issue 13 item 7):
# runs `brdfgen report` on the default profile (ue4) into out/readme-report/, takes a screenshot of its
# report.html with headless Chromium (docs/report.png), copies the D family's chart (docs/report-ndf.svg), and
# rewrites the table between README's "top-findings" marker comments with the first rows of report.md's
# stability findings. Needs a built brdfgen (scripts/run.sh builds it) and chromium (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
rows=${TOP_FINDINGS:-8}
out=out/readme-report
build/cli/brdfgen report --out "$out" >/dev/null
mkdir -p docs
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
DBUS_SESSION_BUS_ADDRESS=disabled: chromium --headless --no-sandbox --disable-gpu --no-first-run \
  --disable-extensions --hide-scrollbars --user-data-dir="$profile" --window-size=1240,1500 \
  --screenshot="$PWD/docs/report.png" "file://$PWD/$out/report.html" >/dev/null 2>&1
cp "$out/ndf.svg" docs/report-ndf.svg
# The findings table of report.md: its header, separator and the first $rows rows.
table=$(awk -v n="$rows" '/^## Stability findings/ {on = 1; next} on && /^\|/ {print; if (++k == n + 2) exit}' \
  "$out/report.md")
[ -n "$table" ] || { echo "readme_report: no findings table in $out/report.md" >&2; exit 1; }
TABLE="$table" awk '
  /<!-- top-findings:begin/ {print; print ENVIRON["TABLE"]; skip = 1; next}
  /<!-- top-findings:end/ {skip = 0}
  !skip {print}' README.md >README.md.tmp
grep -q "<!-- top-findings:begin" README.md.tmp || { rm README.md.tmp; echo "readme_report: README has no top-findings markers" >&2; exit 1; }
mv README.md.tmp README.md
echo "readme_report: docs/report.png ($(stat -c %s docs/report.png) bytes), docs/report-ndf.svg, README's top $rows findings"
