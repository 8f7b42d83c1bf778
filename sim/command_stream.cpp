#include "sim/command_stream.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace knotspan {

namespace {

constexpr int kHeldTicks = 3;  // enough for a jerk difference to see only held or only moving commands
// A state is at rest when the trajectory's own velocity and acceleration are below rounding.
constexpr double kRestTolerance = 1e-9;

bool at_rest(const JointTrajectory& traj, double t) {
  JointVector q(traj.dof()), qd(traj.dof()), qdd(traj.dof());
  traj.evaluate(t, q.data(), qd.data(), qdd.data());
  return qd.cwiseAbs().maxCoeff() <= kRestTolerance && qdd.cwiseAbs().maxCoeff() <= kRestTolerance;
}

}  // namespace

void for_each_command_difference(const JointTrajectory& traj, double rate_hz,
                                 const std::function<void(const CommandDifference&)>& each) {
  if (!(rate_hz > 0.0) || rate_hz > 1e5)
    throw std::invalid_argument("command stream rate must be in (0, 1e5] Hz, got " + std::to_string(rate_hz));
  const int n = traj.dof();
  const double dt = 1.0 / rate_hz, T = traj.duration_s();
  const long last = static_cast<long>(std::ceil(T * rate_hz - 1e-9));  // tick at or after T
  const long first = at_rest(traj, 0.0) ? -kHeldTicks : 0;
  const long end = last + (at_rest(traj, T) ? kHeldTicks : 0);
  // d[0] the command, d[k] its k-th backward difference, at the previous tick (prev) and this one.
  std::array<JointVector, 4> prev, cur;
  for (auto& v : prev) v = JointVector::Zero(n);
  for (auto& v : cur) v = JointVector::Zero(n);
  CommandDifference out;
  for (long k = first; k <= end; ++k) {
    const double t = static_cast<double>(k) * dt;
    traj.evaluate(std::min(std::max(t, 0.0), T), cur[0].data(), nullptr, nullptr);
    const long formed = k - first;  // differences available: up to this order
    for (int order = 1; order <= 3 && order <= formed; ++order) {
      cur[order] = (cur[order - 1] - prev[order - 1]) * rate_hz;
      out.t = t;
      out.order = order;
      out.value = cur[order];
      each(out);
    }
    std::swap(prev, cur);
  }
}

}  // namespace knotspan
