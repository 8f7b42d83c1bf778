#pragma once
// The stylesheet and script of knotspan's report pages, compiled in from report/ (three.js, uPlot and the
// page code, bundled by esbuild at build time: report/build.cjs), so that a report.html is one file that
// opens offline. A build without npm compiles a stand-in (cmake/report_pages.cmake) whose pages show their
// static header and say that the interactive parts were not built.
namespace knotspan {

struct PageAssets {
  const char* style;
  const char* script;
};

// Whether this build carries the real scripts.
bool page_scripts_built();
// report.html of a verified run (sim/run_page.hpp) and of a benchmark (apps/bench_page.hpp).
PageAssets run_page_assets();
PageAssets bench_page_assets();

}  // namespace knotspan
