#!/usr/bin/env bash
# Sets up a Debian 12 machine for fuzzysmc and builds it: installs the Debian packages that are
# missing, configures a Release build in build/ (Ninja) and builds it. Idempotent: when nothing
# is missing and nothing changed it only checks, in a few seconds.
#
#   scripts/setup.sh                everything (libraries, fuzzysmc, tests, benchmarks) in build/
#   scripts/setup.sh fuzzysmc       only the named targets: the study needs no test suite
#   scripts/setup.sh --asan         also the ASan + UBSan build of everything in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."

asan=false
targets=()
for argument in "$@"; do
  case $argument in
    --asan) asan=true ;;
    -*) echo "setup: unknown option $argument (expected --asan or target names)" >&2; exit 2 ;;
    *) targets+=(--target "$argument") ;;
  esac
done

packages=(
  build-essential cmake ninja-build
  libeigen3-dev libboost-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libceres-dev libnlopt-cxx-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  clang strace
  # fuzzylite (optional for the build, found through pkg-config): fuzzysmc_bench times it beside our
  # closed-form centroid, and tests/io/test_fuzzylite_agreement.cpp loads our FLL and FIS in it.
  libfuzzylite-dev pkg-config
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

# A build folder configured by an older version of this script (Unix Makefiles) cannot switch
# generator in place; it is only a cache, so start it afresh.
for folder in build build-asan; do
  if [[ -f $folder/CMakeCache.txt ]] && ! grep -q "^CMAKE_GENERATOR:INTERNAL=Ninja$" "$folder/CMakeCache.txt"; then
    echo "setup: $folder/ was configured for another generator; rebuilding it with Ninja"
    rm -rf "$folder"
  fi
done

jobs=$(nproc)
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs" "${targets[@]}"
if $asan; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j "$jobs"
fi
