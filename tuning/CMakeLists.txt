# fsmc::tuning: controller gains by optimisation (NLopt, used by the sources only; a consumer
# still links libnlopt and the thread library, the library being static).
fsmc_find_package(tuning NLopt 2.7)   # the C library; nlopt.hpp (libnlopt-cxx-dev) wraps it header-only
fsmc_find_package(tuning Threads)

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fsmc_tuning ${sources})
add_library(fsmc::tuning ALIAS fsmc_tuning)
target_include_directories(fsmc_tuning PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(fsmc_tuning PUBLIC cxx_std_20)
target_link_libraries(fsmc_tuning PUBLIC fsmc::core PRIVATE NLopt::nlopt Threads::Threads
                      $<BUILD_INTERFACE:fsmc_warnings>)
fsmc_install_library(fsmc_tuning tuning)
