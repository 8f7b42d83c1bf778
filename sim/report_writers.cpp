#include "sim/report_writers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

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
  for (const char* field : {"q_", "qd_", "qdd_", "q_des_", "tau_cmd_", "tau_applied_", "tau_planned_"})
    for (const JointSummary& j : r.joints) out += std::string(",") + field + j.joint;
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

void write_verify_plot(const VerifyReport& r, StagedFile& file) {
  // Inline datablocks keep the plot independent of verify.csv; ~2000 points are plenty for a 1200 px plot.
  const std::size_t stride = std::max<std::size_t>(1, r.series.size() / 2000);
  std::string script = "set terminal pngcairo size 1200,900 noenhanced\n" + gnuplot_output(file);
  for (const char* block : {"torque", "velocity"}) {
    script += std::string("$") + block + " << EOD\n";
    char buffer[32];
    for (std::size_t k = 0; k < r.series.size(); k += stride) {
      const VerifySample& s = r.series[k];
      std::snprintf(buffer, sizeof(buffer), "%.5f", s.t);
      script += buffer;
      for (std::size_t i = 0; i < r.joints.size(); ++i) {
        const bool torque = block[0] == 't';
        const double v =
            torque ? s.tau_cmd[i] / r.joints[i].effort_limit : s.qd[i] / r.joints[i].velocity_limit;
        std::snprintf(buffer, sizeof(buffer), " %.6g", v);
        script += buffer;
      }
      script += "\n";
    }
    script += "EOD\n";
  }
  script +=
      "set multiplot layout 2,1\nset grid\nset autoscale xfix\nset key outside right\nset xlabel 't [s]'\n";
  const std::string limits = "1 lc rgb 'red' dt 2 lw 2 notitle, -1 lc rgb 'red' dt 2 lw 2 notitle";
  for (const char* block : {"torque", "velocity"}) {
    const bool torque = block[0] == 't';
    script += std::string("set title '") + (torque ? "commanded torque / effort limit" : "velocity / limit") +
              "'\nset yrange [*<-1.2:1.2<*]\nplot ";
    for (std::size_t i = 0; i < r.joints.size(); ++i)
      script += std::string("$") + block + " using 1:" + std::to_string(i + 2) +
                " with lines lw 1.5 title '" + r.joints[i].joint + "', ";
    script += limits + "\n";
  }
  script += "unset multiplot\nset output\n";
  run_gnuplot(script, file);
}

void write_verify_plot(const VerifyReport& r, const std::string& path) {
  StagedFile file(path);
  write_verify_plot(r, file);
  file.commit();
}

}  // namespace knotspan
