# A stand-alone project using an installed knotspan: cmake -S examples/cpp -B build-example
#   -DCMAKE_PREFIX_PATH=<knotspan install prefix>
cmake_minimum_required(VERSION 3.18)
project(knotspan_example LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(knotspan 0.13 REQUIRED)
add_executable(plan_kitchen plan_kitchen.cpp)
target_link_libraries(plan_kitchen PRIVATE knotspan::planner knotspan::sim)
# The installed robots and scenes (models/, scenes/) the example loads.
target_compile_definitions(plan_kitchen PRIVATE KNOTSPAN_DATA_DIR="${knotspan_DATA_DIR}")
