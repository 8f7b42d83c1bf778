#include "planner/gradients/pointwise.hpp"

#include <algorithm>

namespace knotspan {

void PointwiseConstraints::write_values(double* values) {
  std::copy(eval_.g.data(), eval_.g.data() + eval_.g.size(), values);
}

}  // namespace knotspan
