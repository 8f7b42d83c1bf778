#pragma once
// Shared inputs for the sim tests: the UR5e, the kitchen, its tasks, and simple rest-to-rest splines.
#include <Eigen/Core>
#include <string>

#include "planner/world/clearance.hpp"
#include "planner/scene/scene.hpp"
#include "planner/request/task_set.hpp"
#include "planner/spline/trajectory.hpp"
#include "support/kitchen.hpp"
#include "support/test_paths.hpp"

namespace knotspan::test {

inline JointVector state_q(const std::string& name) {
  for (const Task& t : kitchen().tasks.tasks) {
    if (t.start_name == name) return t.start.q;
    if (t.goal_name == name) return t.goal.q;
  }
  return {};
}

// Rest-to-rest spline along the straight joint-space line a -> b: control points move from a to b following
// `profile` (0 .. 1, non-decreasing), so the first and last three coincide and qd = qdd = 0 at both ends.
template <typename Profile>
SplineTrajectory line_spline(const JointVector& a, const JointVector& b, double duration, int num_control,
                             Profile profile) {
  SplineTrajectory s;
  s.basis = BSplineBasis(5, num_control);
  s.duration = duration;
  s.control.resize(num_control, a.size());
  for (int k = 0; k < num_control; ++k) {
    const double w = k < 3 ? 0.0 : k >= num_control - 3 ? 1.0 : profile(double(k - 2) / (num_control - 5));
    s.control.row(k) = ((1.0 - w) * a + w * b).transpose();
  }
  return s;
}

inline SplineTrajectory line_spline(const JointVector& a, const JointVector& b, double duration) {
  return line_spline(a, b, duration, 16, [](double s) { return s; });
}

// Smallest clearance (scene and self) along the spline at n evenly spaced times, with where it happens.
struct PathClearance {
  double min = 1e9;
  double time = 0.0;
};
inline PathClearance path_clearance(const RobotModel& robot, const Scene& scene, const SplineTrajectory& s,
                                    int n) {
  PathClearance out;
  JointVector q(s.dof());
  for (int i = 0; i <= n; ++i) {
    const double t = s.duration * i / n;
    s.evaluate(t, q.data(), nullptr, nullptr);
    const ClearanceReport r = clearance(robot, scene, q.data());
    const double c = std::min(r.min_external, r.self.distance);
    if (c < out.min) out = {c, t};
  }
  return out;
}

}  // namespace knotspan::test
