# fsmc::io: CSV, YAML scenarios and JSON results around fsmc::core. yaml-cpp and nlohmann::json
# appear in its public headers (yaml_reader.hpp, results.hpp).
fsmc_find_package(io yaml-cpp 0.7)
fsmc_find_package(io nlohmann_json 3.10)
fsmc_find_package(io Threads)

file(GLOB FSMC_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fsmc_io ${FSMC_IO_SOURCES})
add_library(fsmc::io ALIAS fsmc_io)
target_include_directories(fsmc_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(fsmc_io PUBLIC cxx_std_20)
target_link_libraries(fsmc_io PUBLIC fsmc::core yaml-cpp nlohmann_json::nlohmann_json
                      PRIVATE Threads::Threads $<BUILD_INTERFACE:fsmc_warnings>)
fsmc_install_library(fsmc_io io)
