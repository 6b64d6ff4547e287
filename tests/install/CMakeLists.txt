# install.OutsideProject: this build installed into a scratch prefix, examples/ configured and built
# against it as another project would (find_package(fuzzysmc)), and the three programs run and
# checked; outside_project.sh says what is checked and why. It builds three small programs, so it
# asks ctest for two processors. The settings go by name (cmake -E env), so an empty one (no
# compiler launcher) cannot shift the others.
add_test(NAME install.OutsideProject
         COMMAND ${CMAKE_COMMAND} -E env
                 "FSMC_BUILD=${PROJECT_BINARY_DIR}" "FSMC_CONFIG=$<CONFIG>" "FSMC_SOURCE=${PROJECT_SOURCE_DIR}"
                 "FSMC_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/outside" "FSMC_CMAKE=${CMAKE_COMMAND}"
                 "FSMC_GENERATOR=${CMAKE_GENERATOR}" "FSMC_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
                 "FSMC_CXX=${CMAKE_CXX_COMPILER}" "FSMC_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/outside_project.sh)
set_tests_properties(install.OutsideProject PROPERTIES LABELS install PROCESSORS 2 TIMEOUT 900)
