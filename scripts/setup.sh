#!/usr/bin/env bash
# scripts/setup.sh — installs brdfgen's build and run dependencies from Debian 12's archive.
# chromium: the report page's browser test (tests/cli/report_browser_test.cpp) and README's screenshot.
# Idempotent: when every package is already installed it only checks and returns (well under a second).
set -euo pipefail
packages=(cmake ninja-build g++ pkg-config clang-format
  glslang-dev glslang-tools spirv-tools libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
  libfmt-dev doctest-dev libcli11-dev nlohmann-json3-dev libmpfr-dev libgmp-dev libtinygltf-dev
  libbenchmark-dev clang-14 libclang-rt-14-dev chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
