# libFuzzer targets, one per input parser plus the distance routines. Configured only with KNOTSPAN_FUZZ=ON,
# which also builds every library with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt).
add_library(knotspan_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(knotspan_fuzz_support PUBLIC knotspan_planner)
target_compile_definitions(knotspan_fuzz_support PUBLIC KNOTSPAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_custom_target(knotspan_fuzzers)
foreach(_name robot scene tasks trajectory distance formats info)
  add_executable(fuzz_${_name} fuzz_${_name}.cpp)
  target_link_libraries(fuzz_${_name} PRIVATE knotspan_fuzz_support)
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(knotspan_fuzzers fuzz_${_name})
endforeach()
