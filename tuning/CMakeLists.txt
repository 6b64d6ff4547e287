# fsmc::tuning: controller gains by optimisation (NLopt).
find_package(Threads REQUIRED)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fsmc_tuning ${sources})
add_library(fsmc::tuning ALIAS fsmc_tuning)
target_include_directories(fsmc_tuning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fsmc_tuning PUBLIC fsmc::core PRIVATE NLopt::nlopt Threads::Threads fsmc_warnings)
