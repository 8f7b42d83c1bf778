#pragma once
// The basis tabled on the uniform grid u = k / intervals, k = 0 .. intervals (the verdict's re-sampling),
// computed once per process for each (degree, control points, intervals) and shared: every plan of a bench
// re-samples the same grid, and the basis is a sixth of a re-sampled point's work.
#include <memory>
#include <vector>

#include "planner/problem/sample_basis.hpp"

namespace knotspan {

// Element k is sample_basis(basis, static_cast<double>(k) / intervals). Thread-safe; intervals >= 1
// (std::invalid_argument otherwise). The table stays valid while the pointer is held.
std::shared_ptr<const std::vector<SampleBasis>> grid_basis(const BSplineBasis& basis, int intervals);

}  // namespace knotspan
