#pragma once
// What a plan is, in one word (in the spirit of Ruckig's Result): two kinds of success and one value per
// cause of failure. docs/status.md says what each proves.
#include <optional>
#include <string>

namespace knotspan {

enum class PlanStatus {
  kOptimal,        // passed the verdict, and the KKT certificate holds at its tolerances
  kFeasible,       // passed the verdict (every true limit holds); not certified a KKT point
  kLimitViolated,  // the best point found breaks a limit: the solver found no feasible plan (not a proof
                   // that none exists)
  kTimeLimit,      // the call's deadline passed first, or the verdict could not judge every sample in time
  kCancelled,      // the caller's cancellation flag stopped the call
  kNonFinite,      // a constraint value or gradient was NaN or infinite
};
// Input that cannot be planned never becomes a Plan: it is an InputError (exit 2) before any work.

const char* to_string(PlanStatus s);  // "OPTIMAL", "FEASIBLE", "LIMIT_VIOLATED", ...
// The status named by to_string(); nullopt for any other text.
std::optional<PlanStatus> parse_plan_status(const std::string& text);
inline bool is_success(PlanStatus s) { return s == PlanStatus::kOptimal || s == PlanStatus::kFeasible; }

}  // namespace knotspan
