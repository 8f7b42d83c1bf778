#include "plot.hpp"

#include <cstdio>

namespace knotspan::cli {

std::string run_gnuplot(const std::string& script) {
  FILE* pipe = popen("gnuplot 2>/dev/null", "w");
  if (!pipe) return "cannot start gnuplot (install gnuplot-nox)";
  std::fwrite(script.data(), 1, script.size(), pipe);
  const int rc = pclose(pipe);
  if (rc != 0) return "gnuplot failed (exit status " + std::to_string(rc) + "; is gnuplot-nox installed?)";
  return "";
}

}  // namespace knotspan::cli
