# The `fuzzysmc` command: one subcommand per job. glog: main.cpp quiets Ceres' log lines.
find_package(CLI11 2.1 REQUIRED)
find_package(glog 0.6 REQUIRED CONFIG)

file(GLOB FSMC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fuzzysmc ${FSMC_CLI_SOURCES})
install(TARGETS fuzzysmc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_link_libraries(fuzzysmc PRIVATE fsmc::core fsmc::io fsmc::identification fsmc::tuning fsmc::study CLI11::CLI11
                      glog::glog fsmc_warnings)
# The version the exported files name (fuzzysmc export).
target_compile_definitions(fuzzysmc PRIVATE FSMC_VERSION="${PROJECT_VERSION}")
