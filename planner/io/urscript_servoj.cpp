#include "planner/io/urscript_servoj.hpp"

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "planner/io/trajectory_io.hpp"
#include "planner/spline/trajectory.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/version.hpp"

namespace knotspan {

namespace {

// The approach to the start state: slow enough for any start a UR reaches (rad/s^2, rad/s).
constexpr double kApproachAcceleration = 0.5;
constexpr double kApproachVelocity = 0.3;
constexpr const char* kJointsComment = "# joints: ";

std::string joint_list(const std::vector<std::string>& joints) {
  std::string out;
  for (const std::string& j : joints) out += (out.empty() ? "" : ", ") + j;
  return out;
}

// URScript takes plain decimals: the fewest decimals that read back as v, at most 20 (1e-20 rad off).
std::string decimal_text(double v) {
  char buf[64];
  for (int decimals = 0; decimals <= 20; ++decimals) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string vector_text(const std::vector<double>& q) {
  std::string out = "[";
  for (std::size_t i = 0; i < q.size(); ++i) out += (i ? ", " : "") + decimal_text(q[i]);
  return out + "]";
}

void in_range(const std::string& field, double v, double lo, double hi, const char* unit) {
  if (!(v >= lo && v <= hi))
    throw_input_error("", field,
                      "must be in [" + number_text(lo) + ", " + number_text(hi) + "] " + unit + " (got " +
                          number_text(v) + ")");
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// A finite number, the whole of `text`.
bool parse_number(const std::string& text, double& v) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(v);
}

// "[a, b, ...], rest" -> the numbers and the text after the bracket; false if malformed.
bool parse_vector(const std::string& args, std::vector<double>& q, std::string& rest) {
  const std::string a = trim(args);
  if (a.empty() || a[0] != '[') return false;
  const auto close = a.find(']');
  if (close == std::string::npos) return false;
  std::stringstream ss(a.substr(1, close - 1));
  q.clear();
  for (std::string cell; std::getline(ss, cell, ',');) {
    double v = 0.0;
    if (!parse_number(cell, v)) return false;
    q.push_back(v);
  }
  rest = trim(a.substr(close + 1));
  return true;
}

std::vector<std::string> comma_cells(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(trim(c));
  return out;
}

}  // namespace

void check_servoj_options(const ServojOptions& o, const std::string& prefix) {
  check_csv_rate(o.rate_hz, prefix + "rate");
  in_range(prefix + "lookahead-time", o.lookahead_time_s, 0.03, 0.2, "s (URScript servoj)");
  in_range(prefix + "gain", o.gain, 100.0, 2000.0, "(URScript servoj)");
}

std::string urscript_servoj_text(const JointTrajectory& trajectory, const std::vector<std::string>& joints,
                                 const ServojOptions& o, const std::string& title) {
  const int n = trajectory.dof();
  if (n != kUrJoints)
    throw_input_error("", "format",
                      "a URScript servoj program moves a UR arm's 6 joints; this trajectory has " +
                          std::to_string(n));
  check_servoj_options(o);
  const double dt = 1.0 / o.rate_hz, T = trajectory.duration_s();
  const long targets = std::max(1L, static_cast<long>(std::ceil(T * o.rate_hz)));
  std::ostringstream os;
  os << "# knotspan " << version() << ": " << title << "\n";
  os << kJointsComment << joint_list(joints) << "\n";
  os << "# " << targets << " servoj targets at " << number_text(o.rate_hz) << " Hz (t = " << number_text(dt)
     << " s), lookahead_time " << number_text(o.lookahead_time_s) << " s, gain " << number_text(o.gain)
     << "; the motion takes " << number_text(T) << " s after the movej to its start\n";
  os << "def knotspan_motion():\n";
  std::vector<double> q(n);
  trajectory.evaluate(0.0, q.data(), nullptr, nullptr);
  os << "  movej(" << vector_text(q) << ", a=" << kApproachAcceleration << ", v=" << kApproachVelocity
     << ")\n";
  const std::string tail = ", 0, 0, " + decimal_text(dt) + ", " + decimal_text(o.lookahead_time_s) +
                           ", " + decimal_text(o.gain) + ")\n";
  for (long k = 1; k <= targets; ++k) {
    trajectory.evaluate(std::min(T, k * dt), q.data(), nullptr, nullptr);
    os << "  servoj(" << vector_text(q) << tail;
  }
  os << "  stopj(2.0)\nend\nknotspan_motion()\n";
  return os.str();
}

SampledTrajectory read_urscript_servoj(const std::string& path, const std::vector<std::string>& joints) {
  std::ifstream in(path);
  if (!in) throw_input_error(path, "", "cannot open URScript program for reading");
  const int n = static_cast<int>(joints.size());
  static const std::regex def_line(R"(def\s+([A-Za-z_][A-Za-z0-9_]*)\s*\(\s*\)\s*:)");
  static const std::regex call(R"(([A-Za-z_][A-Za-z0-9_]*)\s*\((.*)\))");
  std::vector<double> times;
  std::vector<std::vector<double>> rows;
  std::string program, line;
  bool joints_named = false, ended = false, called = false;
  double t = 0.0;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    const std::string where = "line " + std::to_string(line_no);
    if (line.rfind(kJointsComment, 0) == 0) {
      const std::string listed = trim(line.substr(std::string(kJointsComment).size()));
      if (listed != joint_list(joints))
        throw_input_error(path, where,
                          "the program's joints (" + listed + ") are not the robot's, in its order (" +
                              joint_list(joints) + ")");
      joints_named = true;
      continue;
    }
    const std::string s = trim(line.substr(0, line.find('#')));
    if (s.empty()) continue;
    auto refuse = [&](const std::string& why) {
      throw_input_error(path, where, why + " (the reader takes a def with one movej, servoj calls and a stopj)");
    };
    std::smatch m;
    if (called) refuse("nothing may follow the call of the program");
    if (program.empty()) {
      if (!std::regex_match(s, m, def_line)) refuse("expected 'def name():' first");
      program = m[1];
      continue;
    }
    if (ended) {
      if (s != program + "()") refuse("expected the call '" + program + "()'");
      called = true;
      continue;
    }
    if (s == "end") {
      ended = true;
      continue;
    }
    if (!std::regex_match(s, m, call)) refuse("not a movej, servoj or stopj call");
    const std::string name = m[1], args = m[2];
    if (name == "stopj") continue;
    std::vector<double> q;
    std::string rest;
    if ((name != "movej" && name != "servoj") || !parse_vector(args, q, rest))
      refuse("not a movej([...], ...) or servoj([...], ...) call");
    if (static_cast<int>(q.size()) != n)
      throw_input_error(path, where,
                        "target has " + std::to_string(q.size()) + " values for " + std::to_string(n) +
                            " joints");
    if (name == "movej") {
      if (!rows.empty()) refuse("a movej after the first target");
    } else {
      if (rows.empty()) refuse("servoj before the movej to the start");
      // servoj(q, a, v, t, lookahead_time, gain): t is the fourth argument.
      const std::vector<std::string> a = comma_cells(rest.empty() ? rest : rest.substr(1));
      double step = 0.0;
      if (rest.empty() || rest[0] != ',' || a.size() != 5 || !parse_number(a[2], step) || !(step > 0.0))
        refuse("servoj needs its five arguments after q (a, v, t > 0, lookahead_time, gain)");
      t += step;
    }
    if (static_cast<long>(rows.size()) >= kMaxTrajectorySamples)
      throw_input_error(path, where,
                        "more than " + std::to_string(kMaxTrajectorySamples) +
                            " targets, the largest supported (kMaxTrajectorySamples)");
    if (t > kMaxTrajectoryDuration_s)
      throw_input_error(path, where,
                        "the targets reach past the largest supported " + number_text(kMaxTrajectoryDuration_s) +
                            " s (kMaxTrajectoryDuration_s)");
    times.push_back(t);
    rows.push_back(std::move(q));
  }
  if (!joints_named)
    throw_input_error(path, "", "no '# joints: ...' line naming the joints the targets are for");
  if (!called) throw_input_error(path, "", "the program is not complete (def ... end and its call)");
  if (rows.size() < 2)
    throw_input_error(path, "", "needs a movej and at least one servoj target, got " +
                                    std::to_string(rows.size()) + " targets");
  Eigen::MatrixXd q(static_cast<int>(rows.size()), n);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int j = 0; j < n; ++j) q(static_cast<int>(i), j) = rows[i][j];
  return SampledTrajectory(std::move(times), std::move(q));
}

}  // namespace knotspan
