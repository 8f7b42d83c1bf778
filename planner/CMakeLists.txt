# The planner library: robot model, geometry, scene, spline, problem, gradients, solver. No MuJoCo here.
file(GLOB_RECURSE PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(knotspan_planner STATIC ${PLANNER_SOURCES})
# The source root for "planner/...", include/ for the public "knotspan/..." headers.
target_include_directories(knotspan_planner PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
set_target_properties(knotspan_planner PROPERTIES EXPORT_NAME planner)
add_library(knotspan::planner ALIAS knotspan_planner)
target_link_libraries(knotspan_planner
  PUBLIC Eigen3::Eigen
  PRIVATE NLopt::nlopt_cxx nlohmann_json::nlohmann_json ${urdfdom_LIBRARIES} tinyxml2::tinyxml2 yaml-cpp fcl assimp::assimp octomap Threads::Threads
  PkgConfig::IPOPT)
target_include_directories(knotspan_planner PRIVATE $<BUILD_INTERFACE:${urdfdom_INCLUDE_DIRS}>)
# The version's one source is project(knotspan VERSION ...); only version.cpp sees it.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/util/version.cpp PROPERTIES
  COMPILE_DEFINITIONS KNOTSPAN_VERSION="${PROJECT_VERSION}")
