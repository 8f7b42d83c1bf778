# The report pages' scripts (report/): npm ci of report/package-lock.json into the build tree (never the
# source tree), then report/build.cjs bundles three.js, uPlot and report/src with esbuild into a C++ source
# of string constants that knotspan_sim compiles in. Without npm (KNOTSPAN_REPORT_SCRIPTS=OFF, or npm not on
# PATH) a stand-in is compiled: the pages keep their static header and say the rest was not built. npm ci
# prefers its cache (~/.npm): once the packages were fetched, a clean build needs no network.
# Sets KNOTSPAN_PAGE_ASSETS_SOURCE and KNOTSPAN_REPORT_NODE_MODULES (empty without npm).
find_program(KNOTSPAN_NPM npm)
find_program(KNOTSPAN_NODE node)
if(KNOTSPAN_NPM AND KNOTSPAN_NODE)
  set(_report_default ON)
else()
  set(_report_default OFF)
endif()
option(KNOTSPAN_REPORT_SCRIPTS "Bundle the report pages' scripts with npm (report/); needs node and npm" ${_report_default})

set(KNOTSPAN_REPORT_NODE_MODULES "")
if(KNOTSPAN_REPORT_SCRIPTS)
  if(NOT KNOTSPAN_NPM OR NOT KNOTSPAN_NODE)
    message(FATAL_ERROR "KNOTSPAN_REPORT_SCRIPTS needs node and npm on PATH (Debian: nodejs npm; scripts/setup-debian.sh)")
  endif()
  set(_npm_dir ${PROJECT_BINARY_DIR}/report)
  set(KNOTSPAN_REPORT_NODE_MODULES ${_npm_dir}/node_modules)
  set(_installed ${_npm_dir}/node_modules/.package-lock.json)
  file(MAKE_DIRECTORY ${_npm_dir})
  add_custom_command(OUTPUT ${_installed}
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/report/package.json ${PROJECT_SOURCE_DIR}/report/package-lock.json ${_npm_dir}
    COMMAND ${KNOTSPAN_NPM} ci --prefer-offline --no-audit --no-fund --loglevel=error
    WORKING_DIRECTORY ${_npm_dir}
    DEPENDS ${PROJECT_SOURCE_DIR}/report/package.json ${PROJECT_SOURCE_DIR}/report/package-lock.json
    COMMENT "npm ci: the report pages' packages (report/package-lock.json)")
  file(GLOB _report_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/report/src/*)
  set(KNOTSPAN_PAGE_ASSETS_SOURCE ${PROJECT_BINARY_DIR}/report/page_assets.cpp)
  add_custom_command(OUTPUT ${KNOTSPAN_PAGE_ASSETS_SOURCE}
    COMMAND ${KNOTSPAN_NODE} ${PROJECT_SOURCE_DIR}/report/build.cjs ${_npm_dir}/node_modules ${KNOTSPAN_PAGE_ASSETS_SOURCE}
    DEPENDS ${_installed} ${PROJECT_SOURCE_DIR}/report/build.cjs ${_report_sources}
    COMMENT "esbuild: the report pages' scripts")
  # The source is generated here and compiled in sim/: a target orders the two.
  add_custom_target(knotspan_page_assets DEPENDS ${KNOTSPAN_PAGE_ASSETS_SOURCE})
else()
  message(STATUS "knotspan: report.html without its replay and plots (KNOTSPAN_REPORT_SCRIPTS=OFF, the default when node or npm is not on PATH)")
  set(KNOTSPAN_PAGE_ASSETS_SOURCE ${PROJECT_BINARY_DIR}/report/page_assets_stub.cpp)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/page_assets_stub.cpp.in ${KNOTSPAN_PAGE_ASSETS_SOURCE} COPYONLY)
  add_custom_target(knotspan_page_assets)
endif()
