# fsmc::io: CSV, YAML scenarios and JSON results around fsmc::core.
file(GLOB FSMC_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fsmc_io ${FSMC_IO_SOURCES})
add_library(fsmc::io ALIAS fsmc_io)
target_include_directories(fsmc_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fsmc_io PUBLIC fsmc::core yaml-cpp nlohmann_json::nlohmann_json PRIVATE fsmc_warnings)
