#!/usr/bin/env bash
# CI's subset check: fsmc::core alone configures with Eigen and the Boost headers only and
# compiles, as the unity build (its batches) and file by file. Every other package the project
# uses is hidden from find_package (CMAKE_DISABLE_FIND_PACKAGE_*), so a find_package(... REQUIRED)
# that a core-only build reaches fails the configure.
#
#   scripts/check-core-only.sh [FOLDER]    builds in FOLDER-unity and FOLDER-files (default build-core-only)
set -euo pipefail
cd "$(dirname "$0")/.."
folder=${1:-build-core-only}

options=(--no-warn-unused-cli -G Ninja -DCMAKE_BUILD_TYPE=Release -DFSMC_CORE_ONLY=ON -DFSMC_BUILD_TESTS=OFF -DFSMC_BUILD_BENCHMARKS=OFF)
for package in yaml-cpp nlohmann_json CLI11 Ceres NLopt glog benchmark GTest Threads; do
  options+=(-DCMAKE_DISABLE_FIND_PACKAGE_$package=ON)
done
command -v ccache >/dev/null && options+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

for build in unity files; do
  unity=$([[ $build == unity ]] && echo ON || echo OFF)
  echo "core-only: FSMC_UNITY_BUILD=$unity in $folder-$build"
  mkdir -p "$folder-$build"
  cmake -S . -B "$folder-$build" "${options[@]}" -DFSMC_UNITY_BUILD="$unity" >"$folder-$build/configure.log" 2>&1 ||
    { cat "$folder-$build/configure.log"; echo "core-only: the configure needs more than Eigen and Boost (above)" >&2; exit 1; }
  cmake --build "$folder-$build" -j "$(nproc)" --target fsmc_core
done
echo "core-only: fsmc::core builds alone, unity and file by file"
