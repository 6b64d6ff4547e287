# fsmc::identification: third-order plant models from data or motor parameters (Ceres, used by
# the sources only; a consumer still links libceres, the library being static).
fsmc_find_package(identification Ceres 2.1)

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fsmc_identification ${sources})
add_library(fsmc::identification ALIAS fsmc_identification)
target_include_directories(fsmc_identification PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(fsmc_identification PUBLIC cxx_std_20)
target_link_libraries(fsmc_identification PUBLIC fsmc::core PRIVATE Ceres::ceres $<BUILD_INTERFACE:fsmc_warnings>)
fsmc_install_library(fsmc_identification identification)
