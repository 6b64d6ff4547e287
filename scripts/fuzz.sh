#!/usr/bin/env bash
# Fuzzes the CSV, YAML and FLL/FIS readers with libFuzzer under ASan + UBSan for a bounded time each
# (tests/fuzz; Debian's clang). Seeds: the shipped files and the bad-input corpus (tests/corpus);
# a crash is saved in build-fuzz/findings/ and fails the script: make it a corpus file.
#
#   scripts/fuzz.sh            60 s per reader
#   scripts/fuzz.sh 10         10 s per reader
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
[[ $seconds =~ ^[0-9]+$ ]] || { echo "fuzz: expected the seconds per reader, got '$seconds'" >&2; exit 2; }
command -v clang++ >/dev/null || { echo "fuzz: clang++ is missing (apt-get install clang)" >&2; exit 2; }

cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DFSMC_FUZZ=ON -DFSMC_UNITY_BUILD=OFF -DFSMC_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target fsmc_fuzz_csv fsmc_fuzz_yaml fsmc_fuzz_flc

mkdir -p build-fuzz/findings
status=0
for reader in csv yaml flc; do
  corpus=build-fuzz/corpus-$reader   # grows from run to run; the seeds are copied in each time
  mkdir -p "$corpus"
  case $reader in
    csv) seeds=(scenarios/*.csv tests/corpus/csv/*) ;;
    yaml) seeds=(scenarios/*.yaml tests/corpus/{scenario,gains,plant,motor}/*) ;;
    flc) seeds=(tests/cli/golden/*.fll tests/cli/golden/*.fis tests/corpus/flc/*) ;;
  esac
  for seed in "${seeds[@]}"; do cp "$seed" "$corpus/seed-$(basename "$(dirname "$seed")")-$(basename "$seed")"; done
  echo "fuzz: $reader for $seconds s"
  # -rss_limit_mb: a reader must not need more for any input of -max_len bytes.
  if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
       "build-fuzz/fsmc_fuzz_$reader" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
       -artifact_prefix="build-fuzz/findings/$reader-" -print_final_stats=1 "$corpus" 2>"build-fuzz/fuzz-$reader.log"; then
    status=1
    echo "fuzz: $reader FAILED; the input is in build-fuzz/findings/, the report in build-fuzz/fuzz-$reader.log" >&2
    tail -40 "build-fuzz/fuzz-$reader.log" >&2
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "build-fuzz/fuzz-$reader.log" | sed "s/^/fuzz: $reader /"
done
exit $status
