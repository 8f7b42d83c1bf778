#include "planner/io/command_times.hpp"

#include <algorithm>
#include <cmath>

namespace knotspan {

std::vector<double> command_times(double duration_s, double rate_hz) {
  const long steps = std::max(1L, static_cast<long>(std::ceil(duration_s * rate_hz)));
  std::vector<double> t(static_cast<std::size_t>(steps) + 1);
  for (long k = 0; k <= steps; ++k) t[static_cast<std::size_t>(k)] = std::min(duration_s, k / rate_hz);
  return t;
}

}  // namespace knotspan
