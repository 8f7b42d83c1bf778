# Data tools (not part of the planner): knotspan_gen_tasks samples the task sets in scenes/.
add_executable(knotspan_gen_tasks gen_tasks.cpp)
target_link_libraries(knotspan_gen_tasks PRIVATE knotspan_planner CLI11::CLI11)
