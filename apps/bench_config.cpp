#include "bench_config.hpp"

namespace knotspan::cli {

std::string column_label(const BenchConfig& c, const std::string& method, const std::string& solver) {
  return c.solvers.size() > 1 ? method + " (" + solver + ")" : method;
}

std::vector<std::string> column_labels(const BenchConfig& c) {
  std::vector<std::string> out;
  for (const std::string& s : c.solvers)
    for (const std::string& m : c.methods) out.push_back(column_label(c, m, s));
  return out;
}

}  // namespace knotspan::cli
