# libFuzzer targets: each feeds arbitrary bytes to one reader, which must answer with a value or an
# fsmc::InputError, never a crash, a sanitizer report, a hang or an unbounded allocation.
foreach(target IN ITEMS csv yaml flc)
  add_executable(fsmc_fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fsmc_fuzz_${target} PRIVATE fsmc::io fsmc_warnings)
  target_link_options(fsmc_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
