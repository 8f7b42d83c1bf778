#pragma once
// The instants at which a controller's command stream samples a trajectory.
#include <vector>

namespace knotspan {

// k / rate_hz for k = 0, 1, ..., ceil(duration_s * rate_hz), the last held at duration_s: a stream that
// starts at the start state and ends on the goal state, every step one period but the last, which may be
// shorter. rate_hz > 0 and duration_s > 0 (checked by the callers' bounds).
std::vector<double> command_times(double duration_s, double rate_hz);

}  // namespace knotspan
