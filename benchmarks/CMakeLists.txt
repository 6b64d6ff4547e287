# fsmc::study: the classic-vs-fuzzy SMC study that `fuzzysmc benchmark` runs (tables, figures, report).
file(GLOB study_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/study/src/*.cpp)
add_library(fsmc_study ${study_sources})
add_library(fsmc::study ALIAS fsmc_study)
target_include_directories(fsmc_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/study/include)
target_link_libraries(fsmc_study PUBLIC fsmc::core fsmc::io fsmc::identification fsmc::tuning PRIVATE fsmc_warnings)

# Micro-benchmarks (Google Benchmark): every bench_<name>.cpp is the executable build/bench_<name>.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fsmc::core fsmc::io fsmc::identification fsmc::tuning
                        benchmark::benchmark fsmc_warnings)
endforeach()
