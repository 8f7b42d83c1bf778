#include "report.hpp"

#include <cstdio>
#include <sstream>
#include <string>

#include "planner/io/plan_status_json.hpp"

namespace knotspan::cli {

nlohmann::json plan_json(const Plan& p) {
  nlohmann::json margins = nlohmann::json::object();
  for (const auto& [k, v] : p.check.family_worst) margins[k] = v;
  nlohmann::json j = {{"success", p.success},
          {"success_loose", p.success_loose},
          {"duration_s", p.trajectory.duration},
          {"compute_s", p.stats.compute_s},
          {"constraint_s", p.stats.constraint_s},
          {"gradient_s", p.stats.gradient_s},
          {"solver_s", p.stats.solver_s},
          {"n_eval", p.stats.n_eval},
          {"attempts", p.stats.attempts},
          {"solver", p.stats.solver},
          {"solver_status", p.stats.solver_status},
          {"max_violation", p.check.max_violation},
          {"min_clearance_m", p.check.min_clearance_m},
          {"worst_margins", margins},
          {"worst_constraint",
           {{"name", p.check.worst.name},
            {"obstacle", p.check.worst.obstacle},
            {"time_s", p.check.worst.time_s},
            {"value", p.check.worst.value}}},
          {"timing_margin", {{"row", p.timing.row}, {"value", p.timing.value}, {"time_s", p.timing.time_s}}},
          {"failure_reason", p.failure_reason},
          {"notes", p.notes}};
  write_standing(standing_of(p), j);
  return j;
}

namespace {

std::string residual_text(const char* name, double value, double tol) {
  char b[96];
  std::snprintf(b, sizeof b, "%s %.3g (<= %.3g%s)", name, value, tol, value <= tol ? "" : " FAILS");
  return b;
}

// The status line and what backs it: the KKT residuals beside their tolerances, and T against T_lb.
void print_standing(const Plan& p) {
  std::printf("  status           %s\n", to_string(p.status));
  if (p.kkt.evaluated) {
    const KktCertificate& k = p.kkt;
    std::printf("  KKT certificate  %s; %s; %s; %d active rows", k.holds ? "holds" : "does not hold",
                residual_text("stationarity", k.stationarity, k.stationarity_tol).c_str(),
                residual_text("complementarity", k.complementarity, k.complementarity_tol).c_str(),
                k.active_rows);
    std::printf(", %s\n", residual_text("primal", k.primal, k.primal_tol).c_str());
    if (!k.bound_active.empty()) {
      std::string b;
      for (const std::string& n : k.bound_active) b += (b.empty() ? "" : ", ") + n;
      std::printf("  on its bounds    %s\n", b.c_str());
    }
  }
  std::printf("  duration bound   T_lb %.4f s (%s), T / T_lb %.3f\n", p.duration_bound.lower_s,
              p.duration_bound.binding.c_str(), p.duration_ratio);
  if (p.restoration_used) std::printf("  restoration      used (IPOPT)\n");
}

}  // namespace

void print_human(const RunReport& r) {
  const Plan& p = *r.plan;
  std::printf("knotspan %s: %s, method %s\n", r.command.c_str(), r.task_label.c_str(), r.method.c_str());
  if (r.world) {
    std::printf("  robot            %s (%s)\n", robot_files_text(r.world->robot()).c_str(),
                origin_text(*r.world).c_str());
    std::printf("  scene            %s (%s)\n", r.world->scene().file.c_str(), r.world->scene_origin.c_str());
  }
  std::printf("  duration T       %.4f s\n", p.trajectory.duration);
  std::printf(
      "  compute time     %.4f s (constraints %.4f, gradients %.4f, solver %.4f), N_eval %ld, attempts %d\n",
      p.stats.compute_s, p.stats.constraint_s, p.stats.gradient_s, p.stats.solver_s, p.stats.n_eval,
      p.stats.attempts);
  if (!p.stats.solver.empty())
    std::printf("  solver           %s (%s)\n", p.stats.solver.c_str(), p.stats.solver_status.c_str());
  std::ostringstream m;
  for (const auto& [k, v] : p.check.family_worst) {
    if (k == "collision" || k == "self_collision")
      m << " " << k << " " << v * 1e3 << " mm;";
    else
      m << " " << k << " " << v << ";";
  }
  std::printf("  worst margins   %s (normalised rows <= 0 are within limits; clearances in mm)\n",
              m.str().c_str());
  print_standing(p);
  for (const std::string& n : p.notes) std::printf("  note             %s\n", n.c_str());
  if (p.success)
    std::printf("  plan             feasible against the true limits at the samples and 10x between them\n");
  else
    std::printf("  plan             NO FEASIBLE PLAN: %s\n", p.failure_reason.c_str());
  if (!r.verification_summary.empty()) std::printf("  verification     %s\n", r.verification_summary.c_str());
  for (const std::string& o : r.outputs) std::printf("  output           %s\n", o.c_str());
}

void print_json(const RunReport& r) {
  nlohmann::json j = {{"command", r.command},
                      {"task", r.task_label},
                      {"method", r.method},
                      {"plan", plan_json(*r.plan)},
                      {"outputs", r.outputs}};
  if (r.world) j["models"] = world_json(*r.world);
  if (!r.verification.is_null()) j["verification"] = r.verification;
  std::printf("%s\n", j.dump(2).c_str());
}

}  // namespace knotspan::cli
