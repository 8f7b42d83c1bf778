#include "planner/io/trajectory_io.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "planner/formats/file_formats.hpp"
#include "planner/io/command_times.hpp"
#include "planner/request/problem_options.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/json_reader.hpp"
#include "planner/util/version.hpp"

namespace knotspan {

using nlohmann::json;

void check_csv_rate(double rate_hz, const std::string& field) {
  if (!(rate_hz > 0.0 && rate_hz <= kMaxCsvRateHz)) {
    std::ostringstream os;
    os << "must be in (0, " << kMaxCsvRateHz << "] Hz (got " << rate_hz << ")";
    throw_input_error("", field, os.str());
  }
}

namespace {

json vec(const JointVector& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

json state_json(const BoundaryState& s) {
  return {{"q", vec(s.q)}, {"qd", vec(s.qd)}, {"qdd", vec(s.qdd)}};
}

json file_json(const RecordedFile& f) {
  if (f.path.empty()) return nullptr;
  return {{"path", f.path}, {"hash", f.hash}};
}

}  // namespace

std::string trajectory_json_text(const TrajectoryRecord& r, const Plan* plan) {
  const SplineTrajectory& t = r.trajectory;
  json j;
  j["format"] = formats::kTrajectoryFormat;
  j["knotspan_version"] = version();
  j["degree"] = t.basis.degree();
  j["num_control_points"] = t.basis.num_control();
  j["knots"] = t.basis.knots();
  j["duration_s"] = t.duration;
  j["joint_names"] = r.joint_names;
  json cps = json::object();
  for (int q = 0; q < t.dof(); ++q) {
    std::vector<double> c(t.control.rows());
    for (int k = 0; k < t.control.rows(); ++k) c[k] = t.control(k, q);
    cps[r.joint_names[q]] = c;
  }
  j["control_points"] = cps;
  j["boundary"] = {{"start", state_json(r.start)}, {"goal", state_json(r.goal)}};
  j["method"] = r.method;
  j["robot"] = {{"urdf", file_json(r.models.urdf)},
                {"side", file_json(r.models.side)},
                {"srdf", file_json(r.models.srdf)}};
  if (!r.models.tool.path.empty()) j["robot"]["tool"] = file_json(r.models.tool);  // absent: no tool
  j["scene"] = file_json(r.models.scene);
  if (r.payload.declared()) {
    const std::vector<double> v = payload_values(r.payload);
    j["payload"] = {{"mass_kg", v[0]},
                    {"center_of_mass_m", std::vector<double>(v.begin() + 1, v.begin() + 4)},
                    {"inertia_kgm2", std::vector<double>(v.begin() + 4, v.end())}};
  } else {
    j["payload"] = nullptr;
  }
  j["robust"] = r.robust.enabled() ? json(robust_spec_text(r.robust)) : json(nullptr);
  j["task"] = r.task_name;
  if (plan) {
    j["solver"] = {{"name", plan->stats.solver},           {"status", plan->stats.solver_status},
                   {"n_eval", plan->stats.n_eval},         {"attempts", plan->stats.attempts},
                   {"compute_s", plan->stats.compute_s},   {"constraint_s", plan->stats.constraint_s},
                   {"gradient_s", plan->stats.gradient_s}, {"solver_s", plan->stats.solver_s}};
    json margins = json::object();
    for (const auto& [k, v] : plan->check.family_worst) margins[k] = v;
    j["worst_margins"] = margins;
    j["success"] = plan->success;
    j["success_loose"] = plan->success_loose;
    j["notes"] = plan->notes;
    write_standing(standing_of(*plan), j);
  }
  return j.dump(2) + "\n";
}

void write_trajectory_json(const std::string& path, const TrajectoryRecord& r, const Plan* plan) {
  write_file_atomically(path, trajectory_json_text(r, plan));
}

std::string trajectory_csv_text(const SplineTrajectory& t, const std::vector<std::string>& joints,
                                double rate_hz) {
  std::ostringstream os;
  os << "t";
  for (const char* suffix : {"_q", "_qd", "_qdd"})
    for (const std::string& n : joints) os << "," << n << suffix;
  os << "\n" << std::setprecision(10);
  const int n = t.dof();
  std::vector<double> q(n), qd(n), qdd(n);
  for (const double time : command_times(t.duration, rate_hz)) {
    t.evaluate(time, q.data(), qd.data(), qdd.data());
    os << time;
    for (double v : q) os << "," << v;
    for (double v : qd) os << "," << v;
    for (double v : qdd) os << "," << v;
    os << "\n";
  }
  return os.str();
}

void write_trajectory_csv(const std::string& path, const SplineTrajectory& t,
                          const std::vector<std::string>& joints, double rate_hz) {
  write_file_atomically(path, trajectory_csv_text(t, joints, rate_hz));
}

namespace {

const json& field(const std::string& file, const json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key)) throw_input_error(file, key, "missing required field");
  return j.at(key);
}

double number(const std::string& file, const std::string& name, const json& j) {
  if (!j.is_number()) throw_input_error(file, name, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw_input_error(file, name, "expected a finite number");
  return v;
}

std::vector<double> numbers(const std::string& file, const std::string& name, const json& j) {
  if (!j.is_array()) throw_input_error(file, name, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i)
    out.push_back(number(file, name + "[" + std::to_string(i) + "]", j[i]));
  return out;
}

// {path, hash} or null (a robot without SRDF); both strings required.
RecordedFile recorded(const std::string& file, const std::string& name, const json& j, bool nullable) {
  if (j.is_null() && nullable) return {};
  if (!j.is_object()) throw_input_error(file, name, "expected {path, hash}");
  RecordedFile f;
  for (const char* key : {"path", "hash"}) {
    if (!j.contains(key)) throw_input_error(file, name + "." + key, "missing required field");
    const json& v = j.at(key);
    if (!v.is_string() || v.get<std::string>().empty())
      throw_input_error(file, name + "." + key, "expected a non-empty string");
    (std::string(key) == "path" ? f.path : f.hash) = v.get<std::string>();
  }
  return f;
}

ModelProvenance read_provenance(const std::string& file, const json& j) {
  ModelProvenance p;
  const bool has_robot = j.contains("robot"), has_scene = j.contains("scene");
  const bool robot_object = has_robot && j["robot"].is_object();
  const bool scene_object = has_scene && j["scene"].is_object();
  if (robot_object != scene_object && has_robot && has_scene)
    throw_input_error(file, robot_object ? "scene" : "robot", "expected {path, hash} like the other");
  if (!robot_object) {
    // Older files: plain paths without hashes, which prove nothing about the files on disk today.
    if (has_robot && j["robot"].is_string()) p.legacy_robot = j["robot"].get<std::string>();
    if (has_scene && j["scene"].is_string()) p.legacy_scene = j["scene"].get<std::string>();
    return p;
  }
  const json& robot = j["robot"];
  p.urdf = recorded(file, "robot.urdf", field(file, robot, "urdf"), false);
  p.side = recorded(file, "robot.side", field(file, robot, "side"), false);
  p.srdf = recorded(file, "robot.srdf", robot.contains("srdf") ? robot["srdf"] : json(nullptr), true);
  p.tool = recorded(file, "robot.tool", robot.contains("tool") ? robot["tool"] : json(nullptr), true);
  p.scene = recorded(file, "scene", j["scene"], false);
  p.recorded = true;
  return p;
}

JointVector joint_vector(const std::string& file, const std::string& name, const json& j, int n) {
  std::vector<double> v = numbers(file, name, j);
  if (static_cast<int>(v.size()) != n)
    throw_input_error(file, name,
                      "expected " + std::to_string(n) + " values, got " + std::to_string(v.size()));
  return Eigen::Map<JointVector>(v.data(), n);
}

// The record says what was planned; the spline is what runs. A verdict on the spline is only a verdict on the
// record when its ends are the recorded boundary states, to what a JSON round trip of the control points and
// T leaves (about 1e-13 here; the bound is far above that and far below any edit a person would make).
void check_boundary_agrees(const std::string& path, const TrajectoryRecord& r) {
  const SplineTrajectory& t = r.trajectory;
  const int n = t.dof();
  double q[kMaxJoints], qd[kMaxJoints], qdd[kMaxJoints];
  for (const char* end : {"start", "goal"}) {
    const bool start = std::string(end) == "start";
    const BoundaryState& s = start ? r.start : r.goal;
    t.evaluate(start ? 0.0 : t.duration, q, qd, qdd);
    const struct {
      const char* name;
      const double* spline;
      const JointVector& recorded;
      const char* unit;
    } parts[] = {{"q", q, s.q, "rad"}, {"qd", qd, s.qd, "rad/s"}, {"qdd", qdd, s.qdd, "rad/s^2"}};
    for (const auto& part : parts)
      for (int i = 0; i < n; ++i) {
        const double gap = std::abs(part.spline[i] - part.recorded[i]);
        if (gap > kBoundaryAgreement * std::max(1.0, std::abs(part.recorded[i]))) {
          char text[256];
          std::snprintf(text, sizeof text,
                        "%s of joint '%s' is %.9g %s, but the spline's %s is %.9g (differs by %g; "
                        "allowed %g relative): the record is not the trajectory",
                        part.name, r.joint_names[i].c_str(), part.recorded[i], part.unit, end, part.spline[i],
                        gap, kBoundaryAgreement);
          throw_input_error(
              path, std::string("boundary.") + end + "." + part.name + "[" + std::to_string(i) + "]", text);
        }
      }
  }
}

}  // namespace

TrajectoryRecord read_trajectory_json(const std::string& path) {
  const json j = read_json_checked(path, *formats::trajectory(), "trajectory");
  if (j.contains("format") && j["format"] != formats::kTrajectoryFormat)
    throw_input_error(
        path, "format",
        "unknown format " + j["format"].dump() + " (this knotspan reads " + formats::kTrajectoryFormat + ")");
  // Not read further (the format says how to read the file), but a value that is no version is a broken file.
  if (j.contains("knotspan_version") &&
      !(j["knotspan_version"].is_string() &&
        std::regex_match(j["knotspan_version"].get<std::string>(), std::regex(R"(\d+\.\d+\.\d+)"))))
    throw_input_error(path, "knotspan_version",
                      "expected a version x.y.z, got " + j["knotspan_version"].dump());
  TrajectoryRecord r;
  const json& deg = field(path, j, "degree");
  const json& kc = field(path, j, "num_control_points");
  if (!deg.is_number_integer() || !kc.is_number_integer())
    throw_input_error(path, "degree", "expected integers");
  // Range-checked before narrowing to int, which would wrap 4294967299 to 3 and accept it.
  const std::int64_t p64 = deg.get<std::int64_t>(), K64 = kc.get<std::int64_t>();
  // The bounds of the planner's own options (a trajectory file records one of its plans).
  if (p64 < 3 || p64 > kMaxSplineDegree)
    throw_input_error(path, "degree",
                      "must be in [3, " + std::to_string(kMaxSplineDegree) + "], got " + deg.dump());
  if (K64 < p64 + 1 || K64 > kMaxControlPoints)
    throw_input_error(path, "num_control_points",
                      "must be in [degree + 1, " + std::to_string(kMaxControlPoints) +
                          "] (the largest -K), got " + kc.dump());
  const int p = static_cast<int>(p64), K = static_cast<int>(K64);
  r.trajectory.basis = BSplineBasis(p, K);
  std::vector<double> knots = numbers(path, "knots", field(path, j, "knots"));
  if (knots.size() != r.trajectory.basis.knots().size())
    throw_input_error(path, "knots",
                      "expected " + std::to_string(r.trajectory.basis.knots().size()) + " knots");
  for (std::size_t i = 0; i < knots.size(); ++i)
    if (std::abs(knots[i] - r.trajectory.basis.knots()[i]) > 1e-9)
      throw_input_error(path, "knots[" + std::to_string(i) + "]", "not a clamped uniform knot vector");
  r.trajectory.duration = number(path, "duration_s", field(path, j, "duration_s"));
  if (!(r.trajectory.duration > 0.0)) throw_input_error(path, "duration_s", "must be positive");
  if (r.trajectory.duration > kMaxTrajectoryDuration_s)
    throw_input_error(path, "duration_s",
                      j["duration_s"].dump() + " s is above the largest supported " +
                          std::to_string(static_cast<int>(kMaxTrajectoryDuration_s)) +
                          " s (kMaxTrajectoryDuration_s: a replay's physics steps and rows grow with it)");
  const json& names = field(path, j, "joint_names");
  if (!names.is_array() || names.empty() || names.size() > static_cast<std::size_t>(kMaxJoints))
    throw_input_error(path, "joint_names",
                      "expected a list of 1 to " + std::to_string(kMaxJoints) + " names");
  for (const auto& n : names) {
    if (!n.is_string()) throw_input_error(path, "joint_names", "expected strings");
    r.joint_names.push_back(n.get<std::string>());
  }
  const int n = static_cast<int>(r.joint_names.size());
  const json& cps = field(path, j, "control_points");
  r.trajectory.control.resize(K, n);
  for (int q = 0; q < n; ++q) {
    const std::string key = "control_points." + r.joint_names[q];
    if (!cps.is_object() || !cps.contains(r.joint_names[q])) throw_input_error(path, key, "missing");
    std::vector<double> c = numbers(path, key, cps[r.joint_names[q]]);
    if (static_cast<int>(c.size()) != K)
      throw_input_error(path, key, "expected " + std::to_string(K) + " values");
    for (int k = 0; k < K; ++k) r.trajectory.control(k, q) = c[k];
  }
  if (j.contains("boundary")) {
    const json& b = j["boundary"];
    for (const char* end : {"start", "goal"}) {
      const json& s = field(path, b, end);
      BoundaryState& st = std::string(end) == "start" ? r.start : r.goal;
      const std::string base = std::string("boundary.") + end;
      st.q = joint_vector(path, base + ".q", field(path, s, "q"), n);
      st.qd = joint_vector(path, base + ".qd", field(path, s, "qd"), n);
      st.qdd = joint_vector(path, base + ".qdd", field(path, s, "qdd"), n);
    }
    check_boundary_agrees(path, r);
  } else {
    double q0[kMaxJoints], q1[kMaxJoints];
    r.trajectory.evaluate(0.0, q0, nullptr, nullptr);
    r.trajectory.evaluate(r.trajectory.duration, q1, nullptr, nullptr);
    r.start = BoundaryState::at_rest(Eigen::Map<JointVector>(q0, n));
    r.goal = BoundaryState::at_rest(Eigen::Map<JointVector>(q1, n));
  }
  auto text = [&](const char* key) {
    return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
  };
  r.method = text("method");
  r.models = read_provenance(path, j);
  r.task_name = text("task");
  if (j.contains("payload") && j["payload"].is_object()) {
    const json& p = j["payload"];
    std::vector<double> v{number(path, "payload.mass_kg", p["mass_kg"])};
    const std::vector<double> com = numbers(path, "payload.center_of_mass_m", p["center_of_mass_m"]);
    const std::vector<double> inertia = numbers(path, "payload.inertia_kgm2", p["inertia_kgm2"]);
    if (com.size() != 3) throw_input_error(path, "payload.center_of_mass_m", "expected 3 numbers [x, y, z]");
    if (inertia.size() != 6)
      throw_input_error(path, "payload.inertia_kgm2", "expected 6 numbers [ixx, iyy, izz, ixy, ixz, iyz]");
    v.insert(v.end(), com.begin(), com.end());
    v.insert(v.end(), inertia.begin(), inertia.end());
    r.payload = payload_from_values(v, path, "payload");
    if (!r.payload.declared()) throw_input_error(path, "payload.mass_kg", "must be positive (null: no payload)");
  }
  if (j.contains("solver") && j["solver"].is_object()) {
    const json& solver = j["solver"];
    if (solver.contains("name") && solver["name"].is_string()) r.solver = solver["name"].get<std::string>();
    if (solver.contains("status") && solver["status"].is_string())
      r.solver_status = solver["status"].get<std::string>();
    if (solver.contains("compute_s") && solver["compute_s"].is_number())
      r.compute_s = solver["compute_s"].get<double>();
  }
  r.standing = read_standing(path, j);
  return r;
}

}  // namespace knotspan
