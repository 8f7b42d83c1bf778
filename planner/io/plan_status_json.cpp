#include "planner/io/plan_status_json.hpp"

#include <cmath>

#include "planner/util/errors.hpp"

namespace knotspan {

using nlohmann::json;

namespace {

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double number_of(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

PlanStanding standing_of(const Plan& p) {
  PlanStanding s;
  s.present = true;
  s.status = p.status;
  s.kkt = p.kkt;
  s.duration_bound = p.duration_bound;
  s.duration_ratio = p.duration_ratio;
  s.restoration_used = p.restoration_used;
  return s;
}

void write_standing(const PlanStanding& s, json& j) {
  j["status"] = to_string(s.status);
  if (s.kkt.evaluated) {
    const KktCertificate& k = s.kkt;
    j["kkt"] = {{"holds", k.holds},
                {"stationarity", number_or_null(k.stationarity)},
                {"stationarity_tol", k.stationarity_tol},
                {"complementarity", number_or_null(k.complementarity)},
                {"complementarity_tol", k.complementarity_tol},
                {"primal", number_or_null(k.primal)},
                {"primal_tol", k.primal_tol},
                {"active_rows", k.active_rows},
                {"bound_active", k.bound_active}};
  } else {
    j["kkt"] = nullptr;
  }
  const DurationBound& b = s.duration_bound;
  j["duration_lower_bound"] = {
      {"lower_s", b.lower_s}, {"binding", b.binding}, {"joint_s", b.joint_s}, {"tcp_s", b.tcp_s}};
  j["duration_ratio"] = number_or_null(s.duration_ratio);
  j["restoration_used"] = s.restoration_used;
}

PlanStanding read_standing(const std::string& file, const json& j) {
  PlanStanding s;
  if (!j.contains("status")) return s;
  s.present = true;
  const std::optional<PlanStatus> st = parse_plan_status(j["status"].get<std::string>());
  if (!st) throw_input_error(file, "status", "unknown status '" + j["status"].get<std::string>() + "'");
  s.status = *st;
  if (j.contains("kkt") && j["kkt"].is_object()) {
    const json& k = j["kkt"];
    KktCertificate& c = s.kkt;
    c.evaluated = true;
    c.holds = k.value("holds", false);
    c.stationarity = number_of(k, "stationarity");
    c.stationarity_tol = number_of(k, "stationarity_tol");
    c.complementarity = number_of(k, "complementarity");
    c.complementarity_tol = number_of(k, "complementarity_tol");
    c.primal = number_of(k, "primal");
    c.primal_tol = number_of(k, "primal_tol");
    c.active_rows = k.value("active_rows", 0);
    c.bound_active = k.value("bound_active", std::vector<std::string>{});
  }
  if (j.contains("duration_lower_bound") && j["duration_lower_bound"].is_object()) {
    const json& b = j["duration_lower_bound"];
    s.duration_bound.lower_s = number_of(b, "lower_s");
    s.duration_bound.binding = b.value("binding", std::string());
    s.duration_bound.joint_s = b.value("joint_s", std::vector<double>{});
    s.duration_bound.tcp_s = number_of(b, "tcp_s");
  }
  s.duration_ratio = number_of(j, "duration_ratio");
  s.restoration_used = j.value("restoration_used", false);
  return s;
}

}  // namespace knotspan
