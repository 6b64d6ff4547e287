# fsmc::study: the classic-vs-fuzzy SMC study that `fuzzysmc benchmark` runs (tables, figures, report).
file(GLOB study_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/study/src/*.cpp)
add_library(fsmc_study ${study_sources})
add_library(fsmc::study ALIAS fsmc_study)
target_include_directories(fsmc_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/study/include)
target_link_libraries(fsmc_study PUBLIC fsmc::core fsmc::io fsmc::identification fsmc::tuning PRIVATE fsmc_warnings)

# Micro-benchmarks (Google Benchmark), unless FSMC_BUILD_BENCHMARKS=OFF. Every bench_<name>.cpp
# registers benchmarks and is the executable build/bench_<name>; fuzzysmc_bench runs them all in
# one binary. Both print, after the table, the ratios to references measured in the same run and
# the fuzzy-inference table (fuzzysmc_bench_main.cpp). Each file is compiled once, into an object
# library both link.
if(NOT FSMC_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark 1.7 REQUIRED)
add_library(fsmc_bench_main OBJECT fuzzysmc_bench_main.cpp)
target_link_libraries(fsmc_bench_main PUBLIC fsmc::core fsmc::io benchmark::benchmark PRIVATE fsmc_warnings)
add_executable(fuzzysmc_bench)
target_link_libraries(fuzzysmc_bench PRIVATE fsmc_bench_main)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${sources})
  get_filename_component(name ${source} NAME_WE)
  add_library(${name}_cases OBJECT ${source})
  target_link_libraries(${name}_cases PUBLIC fsmc::core fsmc::io fsmc::identification fsmc::tuning
                        benchmark::benchmark PRIVATE fsmc_warnings)
  add_executable(${name})
  target_link_libraries(${name} PRIVATE ${name}_cases fsmc_bench_main)
  target_link_libraries(fuzzysmc_bench PRIVATE ${name}_cases)
endforeach()
# fuzzylite (libfuzzylite-dev, optional; Debian ships a pkg-config file and no CMake package):
# the same diagonal controller built in fuzzylite joins the inference table.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FUZZYLITE QUIET IMPORTED_TARGET fuzzylite)
endif()
if(FUZZYLITE_FOUND AND TARGET bench_fuzzy_cases)
  target_link_libraries(bench_fuzzy_cases PUBLIC PkgConfig::FUZZYLITE)
  target_compile_definitions(bench_fuzzy_cases PRIVATE FSMC_HAVE_FUZZYLITE)
  message(STATUS "fuzzylite found: bench_fuzzy and fuzzysmc_bench compare against it")
else()
  message(STATUS "fuzzylite not found (libfuzzylite-dev): the inference table leaves it out")
endif()
