# One GoogleTest executable per test folder; every folder's test_*.cpp files go into it.
include(GoogleTest)
set(KNOTSPAN_SOURCE_DIR_DEF KNOTSPAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(knotspan_test_folder folder)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT _srcs)
    return()
  endif()
  set(_exe test_${folder})
  add_executable(${_exe} ${_srcs} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp)
  target_include_directories(${_exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${_exe} PRIVATE ${KNOTSPAN_SOURCE_DIR_DEF}
    KNOTSPAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_link_libraries(${_exe} PRIVATE knotspan_planner GTest::gtest_main fcl ${ARGN})
  gtest_discover_tests(${_exe} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
endfunction()

knotspan_test_folder(util)
knotspan_test_folder(geometry)
knotspan_test_folder(robot mujoco::mujoco)
knotspan_test_folder(scene)
knotspan_test_folder(world)
knotspan_test_folder(spline)
knotspan_test_folder(io)
knotspan_test_folder(gradients)
knotspan_test_folder(problem)
knotspan_test_folder(solve)
knotspan_test_folder(sqp)
if(TARGET knotspan_sim)
  knotspan_test_folder(sim knotspan_sim)
endif()
knotspan_test_folder(cli nlohmann_json::nlohmann_json)
# The bad-input suite: one file per class of defect, each test named for the class it stands for.
if(TARGET knotspan_sim)
  knotspan_test_folder(bad_input knotspan_sim nlohmann_json::nlohmann_json)
endif()
# The documentation (tests/docs, pytest): the generated benchmark tables equal their data in docs/bench/, every
# relative link resolves, the README stays a front door, the changelog starts at this version. Debian's Python.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_tests
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/docs)
set_tests_properties(docs_tests PROPERTIES TIMEOUT 120 LABELS docs ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
# report.html in a real browser (tests/report): the pages of a real plan-and-verify, verify and bench, loaded
# by Debian's Chromium through playwright-core (the build's report/node_modules). Skipped (exit 77) when
# /usr/bin/chromium is absent; not registered in a build without the report scripts (cmake/report_pages.cmake).
if(TARGET knotspan_sim AND KNOTSPAN_REPORT_NODE_MODULES)
  add_test(NAME report_page_browser
    COMMAND ${KNOTSPAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report/test_report_page.cjs $<TARGET_FILE:knotspan>
            ${PROJECT_BINARY_DIR}/report_test ${PROJECT_BINARY_DIR}/report_test/report.png)
  set_tests_properties(report_page_browser PROPERTIES TIMEOUT 300 LABELS report SKIP_RETURN_CODE 77
    ENVIRONMENT "NODE_PATH=${KNOTSPAN_REPORT_NODE_MODULES}")
endif()
