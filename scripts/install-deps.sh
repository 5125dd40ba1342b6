#!/usr/bin/env bash
# Installs the Debian 12 packages the build needs, only those missing.
# Run as root (CI and the project's machines are); uses sudo otherwise.
#   scripts/install-deps.sh [--clang]   --clang: also clang and its sanitizer
#                                       and libFuzzer runtime (scripts/fuzz.sh)
set -euo pipefail
packages=(cmake g++ make pkg-config libcgal-dev libgudhi-dev libpcl-dev libopenmesh-dev libeigen3-dev
          libflann-dev libboost-all-dev libtbb-dev libcli11-dev libgtest-dev libbenchmark-dev
          chromium python3  # --snapshot and the report's browser test (tests/report)
          pybind11-dev python3-dev python3-numpy python3-pytest)  # modules/python, tests/python
[ "${1:-}" = --clang ] && packages+=(clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}" >/dev/null
