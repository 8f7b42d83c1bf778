#include "planner/request/problem_options.hpp"

#include <algorithm>

#include "planner/spline/bspline_basis.hpp"
#include "planner/util/errors.hpp"

namespace knotspan {

void check_problem_options(const ProblemOptions& o) {
  if (o.degree < 3)
    throw_input_error("", "degree", "must be at least 3 (got " + std::to_string(o.degree) + ")");
  if (o.degree > kMaxSplineDegree)
    throw_input_error("", "degree",
                      "must be at most " + std::to_string(kMaxSplineDegree) + " (got " + std::to_string(o.degree) +
                          ")");
  if (o.num_control < std::max(o.degree + 1, 7))
    throw_input_error("", "K",
                      "must be at least " + std::to_string(std::max(o.degree + 1, 7)) + " for degree " +
                          std::to_string(o.degree) + " (got " + std::to_string(o.num_control) + ")");
  if (o.samples_per_span < 1)
    throw_input_error("", "samples per span",
                      "must be positive (got " + std::to_string(o.samples_per_span) + ")");
  if (!(o.solver_limit_scale > 0.0 && o.solver_limit_scale <= 1.0))
    throw_input_error("", "solver limit scale", "must be in (0, 1]");
  if (!(o.safety_margin_m >= 0.0)) throw_input_error("", "safety margin", "must not be negative");
  if (!(o.solver_clearance_margin_m >= 0.0))
    throw_input_error("", "solver clearance margin", "must not be negative");
}

DistanceBackend parse_distance_backend(const std::string& name, const std::string& field) {
  if (name == "fast") return DistanceBackend::kFast;
  if (name == "fcl") return DistanceBackend::kFcl;
  throw_input_error("", field, "unknown backend '" + name + "' (fast or fcl)");
}

const char* distance_backend_name(DistanceBackend backend) {
  return backend == DistanceBackend::kFast ? "fast" : "fcl";
}

}  // namespace knotspan
