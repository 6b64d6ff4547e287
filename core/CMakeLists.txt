# fsmc::core: the simulator and everything it needs. Depends on Eigen, and on Boost.Odeint
# (header-only) for the nonlinear truths.
list(TRANSFORM FSMC_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/ OUTPUT_VARIABLE patterns)
file(GLOB sources CONFIGURE_DEPENDS ${patterns})
add_library(fsmc_core ${sources})
add_library(fsmc::core ALIAS fsmc_core)
target_include_directories(fsmc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fsmc_core PUBLIC Eigen3::Eigen Boost::headers PRIVATE fsmc_warnings)
