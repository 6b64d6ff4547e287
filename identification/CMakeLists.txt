# fsmc::identification: third-order plant models from data or motor parameters (Ceres).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fsmc_identification ${sources})
add_library(fsmc::identification ALIAS fsmc_identification)
target_include_directories(fsmc_identification PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fsmc_identification PUBLIC fsmc::core PRIVATE Ceres::ceres fsmc_warnings)
