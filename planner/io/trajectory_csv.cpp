#include "planner/io/trajectory_csv.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "planner/spline/trajectory.hpp"
#include "planner/util/errors.hpp"

namespace knotspan {

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(trim(c));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string joint_list(const std::vector<std::string>& joints) {
  std::string out;
  for (const std::string& j : joints) out += (out.empty() ? "" : ", ") + j;
  return out;
}

}  // namespace

SampledTrajectory read_trajectory_csv(const std::string& path, const std::vector<std::string>& joints) {
  std::ifstream in(path);
  if (!in) throw_input_error(path, "", "cannot open trajectory CSV for reading");
  const int n = static_cast<int>(joints.size());
  std::map<std::string, int> joint_index;
  for (int j = 0; j < n; ++j) joint_index[joints[j]] = j;

  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    header = cells(line);
    break;
  }
  if (header.empty()) throw_input_error(path, "header", "no header line (t,<joint>_q,...)");
  if (header[0] != "t")
    throw_input_error(path, "header", "first column must be 't', got '" + header[0] + "'");
  // column[kind][joint]: kind 0 q, 1 qd, 2 qdd; -1 absent.
  std::vector<std::vector<int>> column(3, std::vector<int>(n, -1));
  for (int c = 1; c < static_cast<int>(header.size()); ++c) {
    const std::string& name = header[c];
    int kind = 0;
    std::string joint = name;
    // <joint>_q, _qd, _qdd, as every knotspan file names them; a bare <joint> is a position; verify.csv's
    // former q_<joint>, qd_<joint>, qdd_<joint> still read.
    if (!joint_index.count(name)) {
      bool found = false;
      for (const auto& [suffix, k] : {std::pair<const char*, int>{"_qdd", 2}, {"_qd", 1}, {"_q", 0}})
        if (ends_with(name, suffix) && joint_index.count(name.substr(0, name.size() - std::strlen(suffix)))) {
          joint = name.substr(0, name.size() - std::strlen(suffix));
          kind = k;
          found = true;
          break;
        }
      for (const auto& [prefix, k] : {std::pair<const char*, int>{"qdd_", 2}, {"qd_", 1}, {"q_", 0}})
        if (!found && name.rfind(prefix, 0) == 0 && joint_index.count(name.substr(std::strlen(prefix)))) {
          joint = name.substr(std::strlen(prefix));
          kind = k;
          found = true;
        }
    }
    auto it = joint_index.find(joint);
    if (it == joint_index.end())
      throw_input_error(path, "header",
                        "column '" + name + "' names no joint of the robot (" + joint_list(joints) + ")");
    if (column[kind][it->second] >= 0)
      throw_input_error(path, "header", "column '" + name + "' repeats " + header[column[kind][it->second]]);
    column[kind][it->second] = c;
  }
  for (int j = 0; j < n; ++j)
    if (column[0][j] < 0)
      throw_input_error(
          path, "header",
          "no position column for joint '" + joints[j] + "' (" + joints[j] + "_q or " + joints[j] + ")");
  bool given[3] = {true, false, false};
  for (int k = 1; k < 3; ++k) {
    int count = 0;
    for (int j = 0; j < n; ++j) count += column[k][j] >= 0;
    if (count != 0 && count != n) {
      int missing = 0;
      while (column[k][missing] >= 0) ++missing;
      throw_input_error(path, "header",
                        std::string(k == 1 ? "velocity" : "acceleration") +
                            " columns are given for some joints " + "but not for '" + joints[missing] +
                            "' (all or none)");
    }
    given[k] = count == n;
  }

  std::vector<double> t;
  std::vector<std::vector<double>> rows[3];
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const std::vector<std::string> v = cells(line);
    const std::string where = "line " + std::to_string(line_no);
    if (v.size() != header.size())
      throw_input_error(
          path, where,
          "expected " + std::to_string(header.size()) + " values, got " + std::to_string(v.size()));
    auto number = [&](int c) {
      std::size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(v[c], &used);
      } catch (...) {
        used = 0;
      }
      if (v[c].empty() || used != v[c].size())
        throw_input_error(path, where + ", column " + header[c], "'" + v[c] + "' is not a number");
      if (!std::isfinite(x))
        throw_input_error(path, where + ", column " + header[c], "'" + v[c] + "' is not finite");
      return x;
    };
    if (static_cast<long>(t.size()) >= kMaxTrajectorySamples)
      throw_input_error(path, where,
                        "more than " + std::to_string(kMaxTrajectorySamples) +
                            " samples, the largest supported (kMaxTrajectorySamples)");
    const double time = number(0);
    if (!t.empty() && time - t.front() > kMaxTrajectoryDuration_s)
      throw_input_error(path, where + ", column t",
                        "time " + v[0] + " s is more than the largest supported " +
                            std::to_string(static_cast<int>(kMaxTrajectoryDuration_s)) +
                            " s after the first sample (kMaxTrajectoryDuration_s)");
    if (!t.empty() && !(time > t.back()))
      throw_input_error(
          path, where + ", column t",
          "time " + v[0] + " s does not increase (previous sample " + std::to_string(t.back()) + " s)");
    t.push_back(time);
    for (int k = 0; k < 3; ++k) {
      if (!given[k]) continue;
      std::vector<double> row(n);
      for (int j = 0; j < n; ++j) row[j] = number(column[k][j]);
      rows[k].push_back(row);
    }
  }
  if (t.size() < 2) throw_input_error(path, "", "needs at least 2 samples, got " + std::to_string(t.size()));
  Eigen::MatrixXd m[3];
  for (int k = 0; k < 3; ++k) {
    if (!given[k]) continue;
    m[k].resize(static_cast<int>(t.size()), n);
    for (std::size_t i = 0; i < t.size(); ++i)
      for (int j = 0; j < n; ++j) m[k](static_cast<int>(i), j) = rows[k][i][j];
  }
  return SampledTrajectory(std::move(t), std::move(m[0]), std::move(m[1]), std::move(m[2]));
}

}  // namespace knotspan
