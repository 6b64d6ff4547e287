# fuzzysmc: design, identify, tune and benchmark sliding-mode controllers (classic and fuzzy).
cmake_minimum_required(VERSION 3.25)
project(fuzzysmc VERSION 0.1.0 DESCRIPTION "Sliding-mode control toolkit" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FSMC_BUILD_TESTS "Build the GoogleTest suites (needs GTest/GMock)" ON)
option(FSMC_BUILD_BENCHMARKS "Build the micro-benchmarks bench_* and fuzzysmc_bench (needs Google Benchmark)" ON)
option(FSMC_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# While one unit of core is being developed, a build may take just that unit:
#   -DFSMC_CORE_ONLY=ON -DFSMC_CORE_SOURCES="fuzzy*.cpp" -DFSMC_CORE_TESTS="test_fuzzy*.cpp"
# It needs Eigen and the Boost headers only (and GTest for its tests).
option(FSMC_CORE_ONLY "Build only fsmc::core and its tests" OFF)
set(FSMC_CORE_SOURCES "*.cpp" CACHE STRING "Glob patterns (in core/src) of the core sources to build")
set(FSMC_CORE_TESTS "*.cpp" CACHE STRING "Glob patterns (in tests/core) of the core tests to build")

# Every dependency is a Debian package found through its own CMake config, by the folder that
# uses it (fsmc_find_package in a library's CMakeLists.txt, which also hands it on to the
# installed package config; find_package in cli/, benchmarks/ and tests/).
include(cmake/warnings.cmake)
include(cmake/sanitizers.cmake)
include(cmake/fuzzing.cmake)
include(cmake/install.cmake)

# The executables land in build/ itself, so that `build/fuzzysmc` is the command the README names.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Unity build of our libraries and the command: each target's sources compiled as one or two
# translation units. Most of our compile time is Eigen, Ceres, CLI11 and nlohmann::json headers
# and their instantiations, paid once per file otherwise, and a clean build of `fuzzysmc` is what
# the README's first command pays on every new machine (the README gives the times). It asks one
# thing of the code: helpers in anonymous namespaces of one library must not share a name. The
# sanitizer preset builds file by file (FSMC_UNITY_BUILD=OFF), which keeps every file compiling on
# its own includes; the test suites are always built file by file.
option(FSMC_UNITY_BUILD "Compile each library as one translation unit (faster clean builds)" ON)
set(CMAKE_UNITY_BUILD ${FSMC_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)

add_subdirectory(core)
if(NOT FSMC_CORE_ONLY)
  add_subdirectory(io)
  add_subdirectory(identification)
  add_subdirectory(tuning)
  add_subdirectory(cli)
  add_subdirectory(benchmarks)
  if(FSMC_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()
# `cmake --install build --prefix P`: the libraries above, their headers and fuzzysmcConfig.cmake.
fsmc_install_package_config()

set(CMAKE_UNITY_BUILD OFF)
if(FSMC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
