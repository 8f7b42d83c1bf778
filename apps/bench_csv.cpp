#include "bench_csv.hpp"

#include <fstream>
#include <limits>
#include <sstream>

#include "planner/util/errors.hpp"

namespace knotspan::cli {

std::string runs_csv_text(const std::vector<BenchRow>& rows) {
  std::ostringstream os;
  os << "method,task,run,seed,success,success_loose,compute_s,gradient_s,constraint_s,solver_s,n_eval,"
        "duration_s,"
        "max_violation,min_clearance_m,solver,qp_s,timing_margin\n";
  os.precision(9);
  for (const BenchRow& r : rows)
    os << r.method << "," << r.task << "," << r.run << "," << r.seed << "," << r.success << ","
       << r.success_loose << "," << r.compute_s << "," << r.gradient_s << "," << r.constraint_s << ","
       << r.solver_s << "," << r.n_eval << "," << r.duration_s << "," << r.max_violation << ","
       << r.min_clearance_m << "," << r.solver << "," << r.qp_s << "," << r.timing_margin << "\n";
  return os.str();
}

std::vector<BenchRow> read_runs_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw_input_error(path, "", "cannot open for reading");
  std::vector<BenchRow> rows;
  std::string line;
  std::getline(in, line);  // header
  for (int n = 2; std::getline(in, line); ++n) {
    std::stringstream ss(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    // 14 columns before the solver choice existed (those runs are SLSQP), 16 before timing_margin, 17 since.
    if (c.size() != 14 && c.size() != 16 && c.size() != 17)
      throw_input_error(path, "line " + std::to_string(n), "expected 14, 16 or 17 columns");
    try {
      BenchRow r;
      r.method = c[0];
      r.task = std::stoi(c[1]);
      r.run = std::stoi(c[2]);
      r.seed = std::stoull(c[3]);
      r.success = c[4] == "1";
      r.success_loose = c[5] == "1";
      r.compute_s = std::stod(c[6]);
      r.gradient_s = std::stod(c[7]);
      r.constraint_s = std::stod(c[8]);
      r.solver_s = std::stod(c[9]);
      r.n_eval = std::stol(c[10]);
      r.duration_s = std::stod(c[11]);
      r.max_violation = std::stod(c[12]);
      r.min_clearance_m = std::stod(c[13]);
      if (c.size() >= 16) {
        r.solver = c[14];
        r.qp_s = std::stod(c[15]);
      }
      r.timing_margin = c.size() >= 17 ? std::stod(c[16]) : std::numeric_limits<double>::quiet_NaN();
      rows.push_back(r);
    } catch (const std::exception&) {
      throw_input_error(path, "line " + std::to_string(n), "malformed number");
    }
  }
  return rows;
}

std::string verified_csv_text(const std::vector<BenchRow>& rows) {
  std::ostringstream os;
  // One line per executed run in runs.csv's order; the solver column tells apart the runs of a
  // --solver slsqp,sqp comparison (same method, task and run).
  os << "method,task,run,verified,first_violation,solver\n";
  for (const BenchRow& r : rows)
    if (r.verified >= 0)
      os << r.method << "," << r.task << "," << r.run << "," << r.verified << "," << r.first_violation << ","
         << r.solver << "\n";
  return os.str();
}

}  // namespace knotspan::cli
