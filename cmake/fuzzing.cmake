# FSMC_FUZZ=ON builds the libFuzzer targets of the readers (tests/fuzz) with ASan + UBSan; every
# library is compiled with libFuzzer's coverage so that the fuzzer sees into the readers.
# Clang only (Debian's clang provides libFuzzer): scripts/fuzz.sh configures and runs them.
option(FSMC_FUZZ "Build the libFuzzer targets of the CSV and YAML readers (needs clang++)" OFF)
if(FSMC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FSMC_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # -Wno-unknown-warning-option: fsmc_warnings names GCC-only warnings (-Wno-restrict).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -Wno-unknown-warning-option)
  add_link_options(-fsanitize=address,undefined)
endif()
