# fsmc::core: the simulator and everything it needs. Depends on Eigen, and on Boost.Odeint
# (header-only, libboost-dev) for the nonlinear truths: both appear in its public headers.
fsmc_find_package(core Eigen3 3.4 NO_MODULE)
fsmc_find_package(core Boost 1.74)

list(TRANSFORM FSMC_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/ OUTPUT_VARIABLE patterns)
file(GLOB sources CONFIGURE_DEPENDS ${patterns})
add_library(fsmc_core ${sources})
add_library(fsmc::core ALIAS fsmc_core)
target_include_directories(fsmc_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(fsmc_core PUBLIC cxx_std_20)
target_link_libraries(fsmc_core PUBLIC Eigen3::Eigen Boost::headers PRIVATE $<BUILD_INTERFACE:fsmc_warnings>)
fsmc_install_library(fsmc_core core)
