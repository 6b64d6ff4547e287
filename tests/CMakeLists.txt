find_package(GTest 1.12 REQUIRED)
include(GoogleTest)

# One test executable per library; every *.cpp in the library's folder is one test file.
function(fsmc_add_test_suite name folder patterns)
  list(TRANSFORM patterns PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/)
  file(GLOB sources CONFIGURE_DEPENDS ${patterns})
  add_executable(${name} ${sources} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gmock GTest::gtest_main fsmc_warnings)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# The core and tuning suites count heap allocations (support/allocation_counter.cpp, which
# replaces the global operator new) to prove that the hot paths allocate nothing.
fsmc_add_test_suite(fsmc_core_tests core "${FSMC_CORE_TESTS}" support/allocation_counter.cpp)
target_link_libraries(fsmc_core_tests PRIVATE fsmc::core)
# test_prefault.cpp tests core's internal page prefault directly.
target_include_directories(fsmc_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)

if(FSMC_CORE_ONLY)
  return()
endif()

fsmc_add_test_suite(fsmc_io_tests io "*.cpp")
target_link_libraries(fsmc_io_tests PRIVATE fsmc::io)
target_compile_definitions(fsmc_io_tests PRIVATE FSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# test_output_folder.cpp tests the output folder's internal manifest (what a run may remove) directly.
target_include_directories(fsmc_io_tests PRIVATE ${PROJECT_SOURCE_DIR}/io/src)
# fuzzylite (libfuzzylite-dev), when installed: test_fuzzylite_agreement.cpp loads our FLL and FIS in it.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(FUZZYLITE QUIET IMPORTED_TARGET fuzzylite)
endif()
if(FUZZYLITE_FOUND)
  target_link_libraries(fsmc_io_tests PRIVATE PkgConfig::FUZZYLITE)
  target_compile_definitions(fsmc_io_tests PRIVATE FSMC_HAVE_FUZZYLITE=1)
endif()

fsmc_add_test_suite(fsmc_identification_tests identification "*.cpp")
target_link_libraries(fsmc_identification_tests PRIVATE fsmc::identification fsmc::io)
# test_timestamp_tick.cpp tests the identification's internal timestamp resolution directly.
target_include_directories(fsmc_identification_tests PRIVATE ${PROJECT_SOURCE_DIR}/identification/src)

fsmc_add_test_suite(fsmc_tuning_tests tuning "*.cpp" support/allocation_counter.cpp)
target_link_libraries(fsmc_tuning_tests PRIVATE fsmc::tuning fsmc::io)
# test_worker_pool.cpp tests the objective's internal worker pool directly.
target_include_directories(fsmc_tuning_tests PRIVATE ${PROJECT_SOURCE_DIR}/tuning/src)

fsmc_add_test_suite(fsmc_study_tests study "*.cpp")
target_link_libraries(fsmc_study_tests PRIVATE fsmc::study)
target_include_directories(fsmc_study_tests PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/study/src)

fsmc_add_test_suite(fsmc_cli_tests cli "*.cpp")
target_link_libraries(fsmc_cli_tests PRIVATE fsmc::io fsmc::tuning fsmc::study)  # tuning: the option tables result.json follows; study: its list of entries
target_compile_definitions(fsmc_cli_tests PRIVATE
  FSMC_EXECUTABLE="$<TARGET_FILE:fuzzysmc>" FSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(fsmc_cli_tests fuzzysmc)

# The installed package as another project sees it (tests/install). Not in a sanitizer or fuzzing
# build: their libraries need the sanitizer runtime at the consumer's link, which the package
# rightly does not hand on.
if(NOT FSMC_SANITIZE AND NOT FSMC_FUZZ)
  add_subdirectory(install)
endif()
