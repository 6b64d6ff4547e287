# Three programs as a user writes them against an installed fuzzysmc:
#   cmake --install build --prefix P
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=P && cmake --build build-examples
# tests/install builds them so, as an outside project, and checks what they print.
cmake_minimum_required(VERSION 3.25)
project(fuzzysmc_examples LANGUAGES CXX)

find_package(fuzzysmc 0.1 REQUIRED COMPONENTS core io identification tuning)
message(STATUS "fuzzysmc ${fuzzysmc_VERSION} from ${fuzzysmc_DIR}")

add_executable(simulate_leg simulate_leg.cpp)      # core alone
target_link_libraries(simulate_leg PRIVATE fsmc::core)

add_executable(identify_plant identify_plant.cpp)  # a CSV record (io) fitted (identification)
target_link_libraries(identify_plant PRIVATE fsmc::io fsmc::identification)

add_executable(tune_gains tune_gains.cpp)          # gains by optimisation
target_link_libraries(tune_gains PRIVATE fsmc::tuning)
