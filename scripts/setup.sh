#!/usr/bin/env bash
# Sets up a Debian 12 machine for fuzzysmc and builds it: installs the Debian packages that are
# missing, configures a Release build in build/ and builds it. Idempotent: when nothing is missing
# and nothing changed it only checks, in a few seconds.
#
#   scripts/setup.sh          Release build in build/
#   scripts/setup.sh --asan   also the ASan + UBSan build in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libceres-dev libnlopt-cxx-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]} > 0)); then
  echo "setup: installing ${missing[*]}"
  as_root=()
  [[ $(id -u) -eq 0 ]] || as_root=(sudo)
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=$(nproc)
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
if [[ ${1:-} == --asan ]]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j "$jobs"
fi
