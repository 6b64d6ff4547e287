# install.OutsideProject: this build installed into a scratch prefix, examples/ configured and built
# against it as another project would (find_package(fuzzysmc)), and the three programs run and
# checked; outside_project.sh says what is checked and why. It builds three small programs, so it
# asks ctest for two processors.
add_test(NAME install.OutsideProject
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outside_project.sh
                 "${PROJECT_BINARY_DIR}" "$<CONFIG>" "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/outside"
                 "${CMAKE_COMMAND}" "${CMAKE_GENERATOR}" "${CMAKE_MAKE_PROGRAM}" "${CMAKE_CXX_COMPILER}" "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(install.OutsideProject PROPERTIES LABELS install PROCESSORS 2 TIMEOUT 900)
