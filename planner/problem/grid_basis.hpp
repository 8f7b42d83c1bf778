#pragma once
// The basis tabled on the uniform grid u = k / intervals, k = 0 .. intervals (the verdict's re-sampling),
// computed once per process for each (degree, control points, intervals) and shared: every plan of a bench
// re-samples the same grid, and the basis is a sixth of a re-sampled point's work.
#include <functional>
#include <memory>
#include <vector>

#include "planner/problem/sample_basis.hpp"

namespace knotspan {

// Element k is sample_basis(basis, static_cast<double>(k) / intervals). Thread-safe; intervals >= 1
// (std::invalid_argument otherwise). The table stays valid while the pointer is held. `stop`, if set, is
// asked every 4096 points of a table being built (~4 ms; the largest problem's table is ~0.25 s): true
// returns null and keeps nothing.
std::shared_ptr<const std::vector<SampleBasis>> grid_basis(const BSplineBasis& basis, int intervals,
                                                           const std::function<bool()>& stop = {});

}  // namespace knotspan
