#include "planner/solve/plan_status.hpp"

#include <array>

namespace knotspan {

namespace {
constexpr std::array<PlanStatus, 6> kAll = {PlanStatus::kOptimal,   PlanStatus::kFeasible,
                                            PlanStatus::kLimitViolated, PlanStatus::kTimeLimit,
                                            PlanStatus::kCancelled, PlanStatus::kNonFinite};
}

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::kOptimal: return "OPTIMAL";
    case PlanStatus::kFeasible: return "FEASIBLE";
    case PlanStatus::kLimitViolated: return "LIMIT_VIOLATED";
    case PlanStatus::kTimeLimit: return "TIME_LIMIT";
    case PlanStatus::kCancelled: return "CANCELLED";
    case PlanStatus::kNonFinite: return "NON_FINITE";
  }
  return "?";
}

std::optional<PlanStatus> parse_plan_status(const std::string& text) {
  for (PlanStatus s : kAll)
    if (text == to_string(s)) return s;
  return std::nullopt;
}

}  // namespace knotspan
