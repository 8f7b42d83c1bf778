#include "sim/report_writers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <nlohmann/json.hpp>

#include "planner/util/number_text.hpp"
#include "sim/contact_check.hpp"
#include "sim/gnuplot.hpp"
#include "sim/sim_error.hpp"

namespace knotspan {
namespace {

using nlohmann::json;

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json violation_json(const Violation& v) {
  return {{"check", v.check},
          {"subject", v.subject},
          {"first_time", v.first_time},
          {"last_time", v.last_time},
          {"worst_time", v.worst_time},
          {"worst_value", number(v.worst_value)},
          {"limit", number(v.limit)},
          {"ratio", number(v.ratio)},
          {"steps", v.steps}};
}

json joint_json(const JointSummary& j) {
  return {{"joint", j.joint},
          {"limits",
           {{"effort", j.effort_limit},
            {"velocity", j.velocity_limit},
            {"acceleration", j.acceleration_limit},
            {"jerk", j.jerk_limit > 0.0 ? json(j.jerk_limit) : json(nullptr)},
            {"torque_rate", j.torque_rate_limit > 0.0 ? json(j.torque_rate_limit) : json(nullptr)},
            {"lower", number(j.lower)},
            {"upper", number(j.upper)}}},
          {"max_torque_cmd", j.max_torque_cmd},
          {"max_torque_applied", j.max_torque_applied},
          {"max_velocity", j.max_velocity},
          {"max_acceleration", j.max_acceleration},
          {"max_command_velocity", j.max_command_velocity},
          {"max_command_acceleration", j.max_command_acceleration},
          {"max_command_jerk", j.max_command_jerk},
          {"max_jerk", j.max_jerk},
          {"max_torque_rate", j.max_torque_rate},
          {"min_position", number(j.min_position)},
          {"max_position", number(j.max_position)},
          {"max_tracking_error", j.max_tracking_error},
          {"max_torque_model_error", j.max_torque_model_error},
          {"saturated_steps", j.saturated_steps}};
}

}  // namespace

std::string verify_json_text(const VerifyReport& r) {
  json j;
  j["passed"] = r.passed;
  if (!r.trajectory.path.empty())
    j["trajectory"] = {{"path", r.trajectory.path}, {"hash", r.trajectory.hash}};
  j["violations"] = json::array();
  for (const Violation& v : r.violations) j["violations"].push_back(violation_json(v));
  j["joints"] = json::array();
  for (const JointSummary& s : r.joints) j["joints"].push_back(joint_json(s));
  j["tcp"] = {{"speed_limit", r.tcp_speed_limit},
              {"max_speed", r.max_tcp_speed},
              {"max_tracking_error", r.max_tcp_tracking_error}};
  j["max_joint_tracking_error"] = r.max_joint_tracking_error;
  j["contacts"] = {{"min_distance", r.min_contact_distance},
                   {"max_penetration", r.max_penetration},
                   {"penetrating_steps", r.contact_steps}};
  // MuJoCo's penetrating contacts that the exact distance refutes: reported, not judged.
  json approximations = json::array();
  for (const ApproximateContact& a : r.approximate_contacts)
    approximations.push_back({{"subject", a.subject},
                              {"steps", a.steps},
                              {"first_time", a.first_time},
                              {"last_time", a.last_time},
                              {"worst_time", a.worst_time},
                              {"worst_mujoco_depth", a.worst_mujoco_depth},
                              {"exact_distance", a.exact_distance},
                              {"min_exact_distance", a.min_exact_distance}});
  j["contacts"]["simulator_approximations"] = {{"steps", r.approximate_contact_steps},
                                               {"count", r.approximate_contacts.size()},
                                               {"exact_tolerance", kExactContactTolerance_m},
                                               {"contacts", std::move(approximations)}};
  j["max_torque_model_error"] = r.max_torque_model_error;
  j["torque_model_error_bound"] = r.torque_model_error_bound;
  j["limit_tolerance"] = r.limit_tolerance;
  j["command_rate_hz"] = r.command_rate_hz;
  j["physics_wall_s"] = r.execution.wall_time;
  j["notes"] = r.notes;
  const ExecutionResult& e = r.execution;
  j["execution"] = {{"trajectory_duration", r.trajectory_duration},
                    {"sim_time", e.sim_time},
                    {"steps", e.steps},
                    {"wall_time", e.wall_time},
                    {"goal_reached", e.goal_reached},
                    {"goal_position_error", e.goal_position_error},
                    {"goal_velocity_error", e.goal_velocity_error},
                    {"diverged", e.diverged},
                    {"warnings", e.warnings}};
  return j.dump(2) + "\n";
}

void write_verify_json(const VerifyReport& r, const std::string& path) {
  write_file_atomically(path, verify_json_text(r));
}

std::string verify_csv_text(const VerifyReport& r) {
  std::string out;
  out.reserve(r.series.size() * (r.joints.size() * 7 + 4) * 14 + 1024);
  out += "t";
  for (const char* field : {"_q", "_qd", "_qdd", "_q_des", "_tau_cmd", "_tau_applied", "_tau_planned"})
    for (const JointSummary& j : r.joints) out += "," + j.joint + field;
  out += ",tcp_speed,joint_tracking_error,tcp_tracking_error,min_contact_distance\n";
  char buffer[32];
  auto put = [&](double v) {
    std::snprintf(buffer, sizeof(buffer), ",%.9g", v);
    out += buffer;
  };
  for (const VerifySample& s : r.series) {
    std::snprintf(buffer, sizeof(buffer), "%.6f", s.t);
    out += buffer;
    for (const JointVector* v : {&s.q, &s.qd, &s.qdd, &s.q_des, &s.tau_cmd, &s.tau_applied, &s.tau_ff})
      for (int i = 0; i < v->size(); ++i) put((*v)[i]);
    put(s.tcp_speed);
    put(s.joint_tracking_error);
    put(s.tcp_tracking_error);
    put(s.min_contact_distance);
    out += "\n";
  }
  return out;
}

void write_verify_csv(const VerifyReport& r, const std::string& path) {
  write_file_atomically(path, verify_csv_text(r));
}

namespace {

// One panel of verify.png: a family's series over time against its limit lines, the spans of its violations
// shaded.
struct PlotPanel {
  std::string title;
  std::vector<std::string> checks;  // the verifier's checks this panel shows
  std::vector<std::string> names;
  std::function<double(const VerifySample&, std::size_t)> value;
  std::vector<double> limits;
};

std::string quoted(const std::string& text) {  // for a gnuplot '...' string
  std::string out;
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out;
}

std::string verdict_line(const VerifyReport& r) {
  if (r.passed) return "PASSED in MuJoCo: no violated check (limit tolerance " + number_text(r.limit_tolerance) + ")";
  std::string s = "FAILED in MuJoCo: " + std::to_string(r.violations.size()) + " violated check(s)";
  if (r.violations.empty()) return s;
  const Violation& v = r.violations.front();
  s += "; first: " + v.check + " " + v.subject + " at t = " + number_text(v.first_time, 4) + " s";
  s += std::isfinite(v.ratio) ? " (" + ratio_text(v.ratio) + "x its limit)" : " (worst " + number_text(v.worst_value, 4) + ")";
  return s;
}

}  // namespace

std::string verify_plot_script(const VerifyReport& r, const VerifyOptions& o, const std::string& output) {
  std::vector<std::string> joints;
  for (const JointSummary& j : r.joints) joints.push_back(j.joint);
  const auto& J = r.joints;
  auto per_joint = [&](double JointSummary::*limit, JointVector VerifySample::*member) {
    return [&J, limit, member](const VerifySample& s, std::size_t i) { return (s.*member)[i] / (J[i].*limit); };
  };
  std::vector<PlotPanel> panels = {
      {"joint position, (q - mid) / half range", {check::kPosition}, joints,
       [&J](const VerifySample& s, std::size_t i) {
         const double half = 0.5 * (J[i].upper - J[i].lower);
         return std::isfinite(half) && half > 0 ? (s.q[i] - 0.5 * (J[i].upper + J[i].lower)) / half : 0.0;
       },
       {-1, 1}},
      {"joint velocity / limit", {check::kVelocity}, joints,
       per_joint(&JointSummary::velocity_limit, &VerifySample::qd), {-1, 1}},
      {"joint acceleration / limit", {check::kAcceleration}, joints,
       per_joint(&JointSummary::acceleration_limit, &VerifySample::qdd), {-1, 1}},
      {"commanded torque / effort limit", {check::kTorque}, joints,
       per_joint(&JointSummary::effort_limit, &VerifySample::tau_cmd), {-1, 1}},
      {"applied torque / effort limit", {check::kAppliedTorque}, joints,
       per_joint(&JointSummary::effort_limit, &VerifySample::tau_applied), {-1, 1}},
      {"TCP speed [m/s]", {check::kTcpSpeed}, {"tcp"},
       [](const VerifySample& s, std::size_t) { return s.tcp_speed; }, {r.tcp_speed_limit}},
      {"min contact distance, robot-scene and self [mm]", {check::kCollision, check::kSelfCollision}, {"contacts"},
       [](const VerifySample& s, std::size_t) { return 1e3 * s.min_contact_distance; },
       {-1e3 * o.penetration_tolerance}},
      {"joint tracking error, max over joints [mrad]", {check::kJointTracking}, {"max |q_des - q|"},
       [](const VerifySample& s, std::size_t) { return 1e3 * s.joint_tracking_error; },
       {1e3 * o.max_joint_tracking_error}},
      {"TCP tracking error [mm]", {check::kTcpTracking}, {"tcp"},
       [](const VerifySample& s, std::size_t) { return 1e3 * s.tcp_tracking_error; },
       {1e3 * o.max_tcp_tracking_error}},
      {"|applied - planned torque| [N m]", {check::kTorqueModel}, joints,
       [](const VerifySample& s, std::size_t i) { return std::abs(s.tau_applied[i] - s.tau_ff[i]); },
       {r.torque_model_error_bound}},
  };
  // Jerk and torque rate where the robot has such limits, as the verifier judges them (verifier.hpp).
  bool jerk = false, rate = false;
  for (const JointSummary& j : J) {
    jerk = jerk || j.jerk_limit > 0.0;
    rate = rate || j.torque_rate_limit > 0.0;
  }
  const double factor = o.simulated_jerk_factor;
  if (jerk)
    panels.push_back({"simulated jerk / (jerk limit x " + number_text(factor) + ")", {check::kJerk}, joints,
                      [&J, factor](const VerifySample& s, std::size_t i) {
                        return J[i].jerk_limit > 0.0 ? s.jerk[i] / (factor * J[i].jerk_limit) : 0.0;
                      },
                      {-1, 1}});
  if (rate)
    panels.push_back({"feed-forward torque rate / limit", {check::kTorqueRate}, joints,
                      [&J](const VerifySample& s, std::size_t i) {
                        return J[i].torque_rate_limit > 0.0 ? s.torque_rate[i] / J[i].torque_rate_limit : 0.0;
                      },
                      {-1, 1}});
  const int rows = static_cast<int>((panels.size() + 1) / 2);
  // Inline datablocks keep the plot independent of verify.csv; ~2000 points are plenty for a 1400 px plot.
  const std::size_t stride = std::max<std::size_t>(1, r.series.size() / 2000);
  std::string script = "set terminal pngcairo size 1400," + std::to_string(300 * rows) +
                       " noenhanced font 'DejaVu Sans,10'\n" + output;
  char buffer[32];
  for (std::size_t p = 0; p < panels.size(); ++p) {
    script += "$p" + std::to_string(p) + " << EOD\n";
    for (std::size_t k = 0; k < r.series.size(); k += stride) {
      const VerifySample& s = r.series[k];
      std::snprintf(buffer, sizeof(buffer), "%.5f", s.t);
      script += buffer;
      for (std::size_t i = 0; i < panels[p].names.size(); ++i) {
        std::snprintf(buffer, sizeof(buffer), " %.6g", panels[p].value(s, i));
        script += buffer;
      }
      script += "\n";
    }
    script += "EOD\n";
  }
  script += "set multiplot layout " + std::to_string(rows) + ",2 title '" + quoted(verdict_line(r)) +
            "' font ',14'\nset grid\nset autoscale xfix\nset key outside right font ',8'\nset xlabel 't [s]'\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const PlotPanel& panel = panels[p];
    script += "unset object\nset title '" + quoted(panel.title) + "'\n";
    int shaded = 0;
    for (const Violation& v : r.violations) {
      if (std::find(panel.checks.begin(), panel.checks.end(), v.check) == panel.checks.end()) continue;
      // A violation of a few steps still shows: at least 0.4 % of the plot's width.
      const double half_step = std::max(5e-4, 0.002 * (r.series.empty() ? 0.0 : r.series.back().t));
      std::snprintf(buffer, sizeof(buffer), "%.6f", v.first_time - half_step);
      script += "set object " + std::to_string(++shaded) + " rect from " + buffer + ", graph 0 to ";
      std::snprintf(buffer, sizeof(buffer), "%.6f", v.last_time + half_step);
      script += std::string(buffer) + ", graph 1 fc rgb '#e03030' fs transparent solid 0.18 noborder behind\n";
    }
    double lo = 0, hi = 0;
    for (double l : panel.limits) {
      lo = std::min(lo, l);
      hi = std::max(hi, l);
    }
    std::snprintf(buffer, sizeof(buffer), "[*<%.6g:%.6g<*]", lo - 0.2 * (hi - lo + 1e-9), hi + 0.2 * (hi - lo + 1e-9));
    script += std::string("set yrange ") + buffer + "\nplot ";
    for (std::size_t i = 0; i < panel.names.size(); ++i)
      script += "$p" + std::to_string(p) + " using 1:" + std::to_string(i + 2) + " with lines lw 1.2 title '" +
                quoted(panel.names[i]) + "', ";
    for (std::size_t l = 0; l < panel.limits.size(); ++l) {
      std::snprintf(buffer, sizeof(buffer), "%.9g", panel.limits[l]);
      script += std::string(buffer) + " lc rgb 'red' dt 2 lw 2 " + (l == 0 ? "title 'limit'" : "notitle") +
                (l + 1 < panel.limits.size() ? ", " : "");
    }
    script += "\n";
  }
  script += "unset multiplot\nset output\n";
  return script;
}

void write_verify_plot(const VerifyReport& r, const VerifyOptions& o, StagedFile& file) {
  run_gnuplot(verify_plot_script(r, o, gnuplot_output(file)), file);
}

void write_verify_plot(const VerifyReport& r, const VerifyOptions& options, const std::string& path) {
  StagedFile file(path);
  write_verify_plot(r, options, file);
  file.commit();
}

}  // namespace knotspan
