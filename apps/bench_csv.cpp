#include "bench_csv.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "planner/util/errors.hpp"
#include "planner/util/schema.hpp"

namespace knotspan::cli {

namespace {

// runs.csv's columns, in the order knotspan writes them. Files of older versions lack the last ones (solver,
// qp_s: before the solver choice, those runs are SLSQP's; timing_margin; status ... restoration_used: read as
// an empty status, NaN residuals and bound, no restoration).
const std::vector<std::string>& runs_columns() {
  static const std::vector<std::string> c = {"method",        "task",
                                             "run",           "seed",
                                             "success",       "success_loose",
                                             "compute_s",     "gradient_s",
                                             "constraint_s",  "solver_s",
                                             "n_eval",        "duration_s",
                                             "max_violation", "min_clearance_m",
                                             "solver",        "qp_s",
                                             "timing_margin", "status",
                                             "kkt_stationarity", "kkt_complementarity",
                                             "kkt_primal",    "duration_lb_s",
                                             "duration_ratio", "restoration_used"};
  return c;
}
constexpr std::size_t kRequiredRunsColumns = 14;  // method ... min_clearance_m

std::vector<std::string> split(const std::string& line) {
  std::stringstream ss(line);
  std::vector<std::string> c;
  for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
  return c;
}

// The header is the file's schema: each column is read by its name, so every name must be one of runs.csv's,
// once, and the first 14 must all be there; a renamed or repeated column is refused, never read into the
// wrong field. Returns, per known column, where it is in the file (-1: absent).
std::vector<int> runs_header(const std::string& path, const std::string& line) {
  const std::vector<std::string>& known = runs_columns();
  std::vector<int> at(known.size(), -1);
  const std::vector<std::string> header = split(line);
  for (std::size_t c = 0; c < header.size(); ++c) {
    const auto it = std::find(known.begin(), known.end(), header[c]);
    if (it == known.end())
      throw_input_error(path, "header", schema::unknown_key_message(header[c], known, "column"));
    int& slot = at[it - known.begin()];
    if (slot >= 0) throw_input_error(path, "header", "column '" + header[c] + "' appears twice");
    slot = static_cast<int>(c);
  }
  for (std::size_t k = 0; k < kRequiredRunsColumns; ++k)
    if (at[k] < 0) throw_input_error(path, "header", "no column '" + known[k] + "'");
  return at;
}

}  // namespace

std::string runs_csv_text(const std::vector<BenchRow>& rows) {
  std::ostringstream os;
  for (std::size_t i = 0; i < runs_columns().size(); ++i) os << (i ? "," : "") << runs_columns()[i];
  os << "\n";
  os.precision(9);
  for (const BenchRow& r : rows)
    os << r.method << "," << r.task << "," << r.run << "," << r.seed << "," << r.success << ","
       << r.success_loose << "," << r.compute_s << "," << r.gradient_s << "," << r.constraint_s << ","
       << r.solver_s << "," << r.n_eval << "," << r.duration_s << "," << r.max_violation << ","
       << r.min_clearance_m << "," << r.solver << "," << r.qp_s << "," << r.timing_margin << "," << r.status
       << "," << r.kkt_stationarity << "," << r.kkt_complementarity << "," << r.kkt_primal << ","
       << r.duration_lb_s << "," << r.duration_ratio << "," << r.restoration_used << "\n";
  return os.str();
}

std::vector<BenchRow> read_runs_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw_input_error(path, "", "cannot open for reading");
  std::vector<BenchRow> rows;
  std::string line;
  if (!std::getline(in, line)) throw_input_error(path, "header", "empty file (no header line)");
  const std::vector<int> at = runs_header(path, line);
  const std::size_t columns = split(line).size();
  for (int n = 2; std::getline(in, line); ++n) {
    const std::vector<std::string> c = split(line);
    if (c.size() != columns)
      throw_input_error(path, "line " + std::to_string(n),
                        "expected " + std::to_string(columns) + " columns like the header, got " +
                            std::to_string(c.size()));
    auto column = [&](const char* name) {
      return at[std::find(runs_columns().begin(), runs_columns().end(), name) - runs_columns().begin()];
    };
    auto cell = [&](const char* name) -> const std::string& { return c[column(name)]; };
    try {
      BenchRow r;
      r.method = cell("method");
      r.task = std::stoi(cell("task"));
      r.run = std::stoi(cell("run"));
      r.seed = std::stoull(cell("seed"));
      r.success = cell("success") == "1";
      r.success_loose = cell("success_loose") == "1";
      r.compute_s = std::stod(cell("compute_s"));
      r.gradient_s = std::stod(cell("gradient_s"));
      r.constraint_s = std::stod(cell("constraint_s"));
      r.solver_s = std::stod(cell("solver_s"));
      r.n_eval = std::stol(cell("n_eval"));
      r.duration_s = std::stod(cell("duration_s"));
      r.max_violation = std::stod(cell("max_violation"));
      r.min_clearance_m = std::stod(cell("min_clearance_m"));
      if (column("solver") >= 0) r.solver = cell("solver");
      if (column("qp_s") >= 0) r.qp_s = std::stod(cell("qp_s"));
      r.timing_margin = column("timing_margin") >= 0 ? std::stod(cell("timing_margin"))
                                                     : std::numeric_limits<double>::quiet_NaN();
      // Absent columns (older files) read as not known: NaN, never as a measured 0.
      auto real = [&](const char* name) {
        return column(name) >= 0 ? std::stod(cell(name)) : std::numeric_limits<double>::quiet_NaN();
      };
      if (column("status") >= 0) r.status = cell("status");
      r.kkt_stationarity = real("kkt_stationarity");
      r.kkt_complementarity = real("kkt_complementarity");
      r.kkt_primal = real("kkt_primal");
      r.duration_lb_s = real("duration_lb_s");
      r.duration_ratio = real("duration_ratio");
      r.restoration_used = column("restoration_used") >= 0 && cell("restoration_used") == "1";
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
