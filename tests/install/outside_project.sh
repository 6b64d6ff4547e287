#!/usr/bin/env bash
# install.OutsideProject (tests/install/CMakeLists.txt): the package as another project sees it.
#   1. `cmake --install` of the build into SCRATCH/prefix: every public header is there.
#   2. The installed CMake files hand on nothing of our build: no warning or sanitizer flag, not
#      fsmc_warnings, no path into the source or build tree; each library asks for C++20.
#   3. examples/ configured with nothing but CMAKE_PREFIX_PATH=SCRATCH/prefix, and built.
#   4. Each library brings its own dependencies and no other: the core program does not link
#      Ceres, NLopt or yaml-cpp (its ELF NEEDED entries), the identification one links Ceres and
#      yaml-cpp but not NLopt, the tuning one NLopt but not Ceres or yaml-cpp.
#   5. The programs' figures against values that do not come from the programs (below).
#
# Settings (tests/install/CMakeLists.txt sets them from the build): FSMC_BUILD (the build folder),
# FSMC_CONFIG, FSMC_SOURCE, FSMC_SCRATCH (emptied first), FSMC_CMAKE, FSMC_GENERATOR,
# FSMC_MAKE_PROGRAM, FSMC_CXX and FSMC_LAUNCHER (may be empty).
set -euo pipefail
build=$FSMC_BUILD config=$FSMC_CONFIG source=$FSMC_SOURCE scratch=$FSMC_SCRATCH cmake=$FSMC_CMAKE
generator=$FSMC_GENERATOR make_program=${FSMC_MAKE_PROGRAM:-} cxx=$FSMC_CXX launcher=${FSMC_LAUNCHER:-}
prefix=$scratch/prefix
fail() { echo "install.OutsideProject: $*" >&2; exit 1; }

rm -rf "$scratch"
mkdir -p "$scratch"
"$cmake" --install "$build" --prefix "$prefix" --config "$config" >"$scratch/install.log" ||
  { cat "$scratch/install.log"; fail "cmake --install failed"; }

# 1. The installed headers are exactly the libraries' public headers (core's with the two that
# core/CMakeLists.txt generates from its lists of laws and mechanism kinds).
for library in core io identification tuning; do
  generated=""
  [[ $library == core ]] &&
    generated=$'./fsmc/core/law_headers.hpp\n./fsmc/core/law_list.hpp\n./fsmc/core/mechanism_headers.hpp\n./fsmc/core/mechanism_list.hpp'
  diff <( (cd "$source/$library/include" && find . -name '*.hpp'; [[ -n $generated ]] && echo "$generated") | sort) \
       <(cd "$prefix/include" && find "./fsmc/$library" -name '*.hpp' | sort) ||
    fail "the installed headers of $library differ from $library/include (above)"
done

# 2. What the package hands on.
config_dir=$(dirname "$(find "$prefix" -name fuzzysmcConfig.cmake)")
[[ -f $config_dir/fuzzysmcConfigVersion.cmake ]] || fail "no fuzzysmcConfigVersion.cmake"
for library in core io identification tuning; do
  targets=$config_dir/fuzzysmc-$library-targets.cmake
  [[ -f $targets ]] || fail "no $targets"
  grep -q 'INTERFACE_COMPILE_FEATURES "cxx_std_20"' "$targets" || fail "fsmc::$library does not ask for cxx_std_20"
done
leaks=$(grep -nE -- '-W[a-z]|-fsanitize|fsmc_warnings' "$config_dir"/*.cmake || true
        grep -nF -e "$source" -e "$build" "$config_dir"/*.cmake || true)
[[ -z $leaks ]] || fail "the installed package hands on flags or paths of our build:"$'\n'"$leaks"

# 3. examples/ as an outside project.
options=(-G "$generator" -DCMAKE_BUILD_TYPE="$config" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx"
         -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
[[ -n $make_program ]] && options+=(-DCMAKE_MAKE_PROGRAM="$make_program")
[[ -n $launcher ]] && options+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
"$cmake" -S "$source/examples" -B "$scratch/examples" "${options[@]}" >"$scratch/configure.log" 2>&1 ||
  { cat "$scratch/configure.log"; fail "examples/ does not configure against the installed package"; }
grep -q "^fuzzysmc_DIR:PATH=$prefix/" "$scratch/examples/CMakeCache.txt" ||
  fail "examples/ found another fuzzysmc: $(grep '^fuzzysmc_DIR' "$scratch/examples/CMakeCache.txt")"
"$cmake" --build "$scratch/examples" --config "$config" -j 2 >"$scratch/build.log" 2>&1 ||
  { cat "$scratch/build.log"; fail "examples/ does not build against the installed package"; }
program() { find "$scratch/examples" -type f -name "$1" -perm -u+x | head -n 1; }

# 4. Link lines, read back from the programs' NEEDED entries. Debian's Ceres is a static library:
#    its shared dependencies (glog, CHOLMOD) stand for it.
ceres='libceres|libglog|libcholmod' nlopt='libnlopt' yaml='libyaml-cpp'
needs() { readelf -d "$(program "$1")" | grep -qE "NEEDED.*\[($2)"; }
for library in "$ceres" "$nlopt" "$yaml"; do ! needs simulate_leg "$library" || fail "simulate_leg links ($library)"; done
needs identify_plant "$ceres" && needs identify_plant "$yaml" || fail "identify_plant does not link Ceres and yaml-cpp"
! needs identify_plant "$nlopt" || fail "identify_plant links NLopt"
needs tune_gains "$nlopt" || fail "tune_gains does not link NLopt"
for library in "$ceres" "$yaml"; do ! needs tune_gains "$library" || fail "tune_gains links ($library)"; done

# 5. The figures. value PROGRAM_OUTPUT "key" prints the number after "key = ".
value() { awk -v key="$2 = " 'index($0, key) == 1 { print substr($0, length(key) + 1) + 0; found = 1; exit }
                               END { if (!found) exit 1 }' <<<"$1" || fail "no '$2 = ' in:"$'\n'"$1"; }
check() { awk "BEGIN { exit !($2) }" || fail "$1"; }

# simulate_leg: the paper's servo, fuzzy SMC with the paper's gains (c0 = 1e4, input scale 0.6,
# output scale 0.4: the fuzzy term reaches its largest, 0.4 * 8/3 V, for |S| >= 3 / 0.6 = 5), and
# |d| <= D = 1500 rad/s^3, sampled at h = 1 ms. Outside |S| <= 5 that term is at its largest and
# beats D (b0 * 1.0667 V = 3208 > 1500), so S goes back; within one sample it moves by at most
# h (b0 1.0667 + D) = 4.71 (the law's model part is exact at every sample; its drift within one
# is of order h^2, a fraction of that on this slow reference): |S| <= 9.71 rad/s^2. And |e| is S
# through 1 / (s^2 + 200 s + 1e4), a positive impulse response of integral 1/c0: |e| <= max |S| / c0
# (1 % for the samples of S standing for its supremum).
out=$("$(program simulate_leg)") || fail "simulate_leg failed"
echo "$out"
e=$(value "$out" "max |e|")
s=$(value "$out" "max |S|")
s_c0=$(value "$out" "max |S| / c0")
check "simulate_leg: max |S| = $s rad/s^2 is outside the reaching band 9.71" "$s <= 9.71 && $s > 0"
check "simulate_leg: max |e| = $e rad exceeds max |S| / c0 = $s_c0" "$e <= 1.01 * $s_c0 && $e > 0"

# identify_plant on two records of the full-order model of the paper's motor (RK4, no friction,
# 0.1 % noise), whose transfer function is its reduced plant (README, "The model"): b0 = 3007.477,
# a1 = 121076.01, a2 = 476.674. The shipped step, scenarios/servo-step.csv, pins b0/a1 =
# 0.0248396 rad/s per V (to 0.2 %) and not b0 alone; a PRBS record, written by the installed
# `fuzzysmc identify --make-sample`, pins b0, a1 and a2 each: within three standard errors and 2 %.
out=$("$(program identify_plant)" "$source/scenarios/servo-step.csv") || fail "identify_plant failed on the step"
echo "$out"
gain=$(value "$out" "velocity gain b0/a1")
check "identify_plant: b0/a1 = $gain, not 0.0248396 within 0.2 %" "$gain > 0.0248396 * 0.998 && $gain < 0.0248396 * 1.002"
"$prefix/bin/fuzzysmc" identify --make-sample "$scratch/prbs.csv" --input prbs >/dev/null || fail "fuzzysmc --make-sample failed"
out=$("$(program identify_plant)" "$scratch/prbs.csv") || fail "identify_plant failed on the PRBS record"
echo "$out"
for known in "b0 3007.477" "a1 121076.01" "a2 476.674"; do
  read -r name truth <<<"$known"
  line=$(grep "^$name = " <<<"$out") || fail "no $name in the identification"
  estimate=$(awk '{ print $3 }' <<<"$line")
  se=$(awk '{ print $5 }' <<<"$line")
  check "identify_plant: $name = $estimate +- $se, not $truth" \
        "($estimate - $truth)^2 <= (3 * $se)^2 && ($estimate - $truth)^2 <= (0.02 * $truth)^2"
done

# tune_gains: the starting gains cost w_error + w_chatter = 1.1 by the cost's definition
# (tuning/objective.hpp), the tuned ones less, and a plain simulation of the tuned gains by
# fsmc::run reproduces the tuner's cost.
out=$("$(program tune_gains)") || fail "tune_gains failed"
echo "$out"
start=$(value "$out" "start cost")
tuned=$(value "$out" "tuned cost")
again=$(value "$out" "tuned cost by simulation")
check "tune_gains: the start costs $start, not 1.1" "$start > 1.1 - 1e-9 && $start < 1.1 + 1e-9"
check "tune_gains: the tuned cost $tuned is not below the start's $start" "$tuned < $start"
check "tune_gains: the simulation gives $again for the tuned cost $tuned" "($again - $tuned)^2 <= (1e-9 * $tuned)^2"
echo "install.OutsideProject: passed"
