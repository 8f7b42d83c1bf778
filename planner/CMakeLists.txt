# The planner library: robot model, geometry, scene, spline, problem, gradients, solver. No MuJoCo here.
file(GLOB_RECURSE PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(knotspan_planner STATIC ${PLANNER_SOURCES})
target_include_directories(knotspan_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(knotspan_planner
  PUBLIC Eigen3::Eigen
  PRIVATE NLopt::nlopt_cxx nlohmann_json::nlohmann_json ${urdfdom_LIBRARIES} tinyxml2::tinyxml2 yaml-cpp fcl assimp::assimp Threads::Threads)
target_include_directories(knotspan_planner PRIVATE ${urdfdom_INCLUDE_DIRS})
