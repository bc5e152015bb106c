#!/usr/bin/env bash
# scripts/run.sh — README command 1: set up, build, and run the main job on the built-in default: emit
# every term of the default profile (ue4) in all three languages into out/, say what was written, verify
# them on lavapipe (exit status 1 if a check fails), then write the profile's report (error against run time,
# the stability findings) into out/ and print the path of its page, out/report.html.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)" --target brdfgen
build/cli/brdfgen emit --target hlsl,glsl,cpp -o out/
build/cli/brdfgen verify
build/cli/brdfgen report --out out | grep -v "^wrote "
echo "report: $PWD/out/report.html (open it in a browser)"
