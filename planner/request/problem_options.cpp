#include "planner/request/problem_options.hpp"

#include <algorithm>
#include <cmath>

#include "planner/spline/bspline_basis.hpp"
#include "planner/util/errors.hpp"

namespace knotspan {

namespace {

[[noreturn]] void above(const char* field, int value, int largest, const char* what) {
  throw_input_error("", field,
                    std::to_string(value) + " is above the largest supported " + std::to_string(largest) +
                        " (" + what + ")");
}

}  // namespace

void check_problem_options(const ProblemOptions& o) {
  if (o.degree < 3)
    throw_input_error("", "degree", "must be at least 3 (got " + std::to_string(o.degree) + ")");
  if (o.degree > kMaxSplineDegree) above("degree", o.degree, kMaxSplineDegree, "B-spline degree");
  if (o.num_control < smallest_control_points(o.degree))
    throw_input_error("", "K",
                      "must be at least " + std::to_string(smallest_control_points(o.degree)) +
                          " for degree " + std::to_string(o.degree) + " (got " +
                          std::to_string(o.num_control) + ")");
  if (o.num_control > kMaxControlPoints)
    above("K", o.num_control, kMaxControlPoints, "control points per joint");
  if (o.samples_per_span < 1)
    throw_input_error("", "samples per span",
                      "must be positive (got " + std::to_string(o.samples_per_span) + ")");
  if (o.samples_per_span > kMaxSamplesPerSpan)
    above("samples per span", o.samples_per_span, kMaxSamplesPerSpan, "constraint samples per knot span");
  if (!(o.solver_limit_scale > 0.0 && o.solver_limit_scale <= 1.0))
    throw_input_error("", "solver limit scale", "must be in (0, 1]");
  if (!(o.safety_margin_m >= 0.0)) throw_input_error("", "safety margin", "must not be negative");
  if (!std::isfinite(o.safety_margin_m)) throw_input_error("", "safety margin", "must be finite");
  if (!(o.solver_clearance_margin_m >= 0.0))
    throw_input_error("", "solver clearance margin", "must not be negative");
  if (!std::isfinite(o.solver_clearance_margin_m))
    throw_input_error("", "solver clearance margin", "must be finite");
  check_robust_spec(o.robust, "robust");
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
