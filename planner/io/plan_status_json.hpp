#pragma once
// A plan's status, KKT certificate, duration bound and restoration use as JSON: the same block in
// trajectory.json, `knotspan plan --json` and the Python binding. A number that is not finite (a ratio
// without a bound, a residual not evaluated) is null; reading it back gives NaN.
#include <nlohmann/json.hpp>
#include <string>

#include "planner/solve/plan.hpp"

namespace knotspan {

// What a file records of a plan's standing (absent from older files: `present` false).
struct PlanStanding {
  bool present = false;
  PlanStatus status = PlanStatus::kLimitViolated;
  KktCertificate kkt;  // evaluated false where the file has `kkt: null`
  DurationBound duration_bound;
  double duration_ratio = std::numeric_limits<double>::quiet_NaN();
  bool restoration_used = false;
};

PlanStanding standing_of(const Plan& plan);
// {"status", "kkt", "duration_lower_bound", "duration_ratio", "restoration_used"} as fields of `into`.
void write_standing(const PlanStanding& s, nlohmann::json& into);
// The same fields from a file `j` already checked against its schema; InputError naming the file and field
// for an unknown status.
PlanStanding read_standing(const std::string& file, const nlohmann::json& j);

}  // namespace knotspan
