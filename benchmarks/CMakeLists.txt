# Micro-benchmarks (Google Benchmark): every bench_<name>.cpp is the executable build/bench_<name>.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fsmc::core fsmc::io benchmark::benchmark fsmc_warnings)
endforeach()
