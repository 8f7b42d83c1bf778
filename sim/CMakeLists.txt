# The simulator: MuJoCo model building, torque-controlled executor, verifier, OSMesa renderer. Depends on planner.
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(SIM_SOURCES)
  find_package(PNG REQUIRED)  # frame_writers.cpp: PNG frames
  set_source_files_properties(${KNOTSPAN_PAGE_ASSETS_SOURCE} PROPERTIES GENERATED TRUE)
  add_library(knotspan_sim STATIC ${SIM_SOURCES} ${KNOTSPAN_PAGE_ASSETS_SOURCE})
  add_dependencies(knotspan_sim knotspan_page_assets)
  target_include_directories(knotspan_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> PRIVATE ${OSMESA_INCLUDE_DIR})
  set_target_properties(knotspan_sim PROPERTIES EXPORT_NAME sim)
  add_library(knotspan::sim ALIAS knotspan_sim)
  target_link_libraries(knotspan_sim PUBLIC knotspan_planner mujoco::mujoco
    PRIVATE ${OSMESA_LIBRARY} tinyxml2::tinyxml2 nlohmann_json::nlohmann_json PNG::PNG)
endif()
