#include "sim/clearance_tube.hpp"

#include <algorithm>
#include <cmath>

#include "planner/robot/kinematics.hpp"
#include "planner/world/clearance.hpp"

namespace knotspan {

ClearanceTube clearance_tube(const RobotModel& robot, const Scene& scene, const JointTrajectory& plan,
                             double dt_s) {
  ClearanceTube tube;
  tube.dt_s = dt_s;
  const int steps = static_cast<int>(std::ceil(plan.duration_s() / dt_s - 1e-9));
  FrameState fs;
  ShapeArray shapes;
  for (int k = 0; k <= steps; ++k) {
    JointVector q(robot.dof());
    plan.evaluate(std::min(k * dt_s, plan.duration_s()), q.data(), nullptr, nullptr);
    forward_kinematics(robot, q.data(), fs);
    world_shapes(robot, fs, shapes);
    std::vector<double> external(robot.external_shapes.size()), self(robot.self_pairs.size());
    for (std::size_t e = 0; e < external.size(); ++e)
      external[e] = nearest_obstacle(shapes[robot.external_shapes[e]], scene).distance;
    for (std::size_t p = 0; p < self.size(); ++p)
      self[p] = distance_value(shapes[robot.self_pairs[p].first], shapes[robot.self_pairs[p].second]);
    tube.q.push_back(std::move(q));
    tube.external.push_back(std::move(external));
    tube.self.push_back(std::move(self));
  }
  return tube;
}

double shape_deviation(const RobotShape& planned, const RobotShape& actual) {
  if (planned.kind == RobotShapeKind::kCapsule)
    return std::max((planned.capsule.a - actual.capsule.a).norm(), (planned.capsule.b - actual.capsule.b).norm());
  const Box p = planned.box(), a = actual.box();
  double worst = 0.0;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1 ? 1 : -1) * p.half_extents.x(), (c & 2 ? 1 : -1) * p.half_extents.y(),
                                 (c & 4 ? 1 : -1) * p.half_extents.z());
    worst = std::max(worst, ((p.center + p.rotation * corner) - (a.center + a.rotation * corner)).norm());
  }
  return worst;
}

namespace {

void consider(TubeWorst& w, double deviation, double clearance, const std::string& subject) {
  const double ratio = clearance > 0.0 ? deviation / clearance : std::numeric_limits<double>::infinity();
  if (ratio > w.ratio || w.subject.empty()) w = {ratio, deviation, clearance, subject};
}

}  // namespace

RobotShape moved_with_body(const RobotShape& shape, int body, const FrameState& from, const FrameState& to) {
  const Eigen::Matrix3d R = to.rotation(body) * from.rotation(body).transpose();
  return rigidly_moved(shape, R, to.origin(body) - R * from.origin(body));
}

RobotShape rigidly_moved(const RobotShape& shape, const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  RobotShape out = shape;
  if (shape.kind == RobotShapeKind::kCapsule) {
    out.capsule.a = R * shape.capsule.a + p;
    out.capsule.b = R * shape.capsule.b + p;
  } else {
    const Box b = shape.box();
    out.set_box(R * b.center + p, R * b.rotation, b.half_extents);
  }
  return out;
}

TubeWorst tube_worst(const RobotModel& robot, const ClearanceTube& tube, int k, const FrameState& actual_fs) {
  k = std::clamp(k, 0, static_cast<int>(tube.q.size()) - 1);
  FrameState planned_fs;
  forward_kinematics(robot, tube.q[k].data(), planned_fs);
  ShapeArray planned, actual;
  world_shapes(robot, planned_fs, planned);
  world_shapes(robot, actual_fs, actual);
  TubeWorst w;
  for (std::size_t e = 0; e < robot.external_shapes.size(); ++e) {
    const int s = robot.external_shapes[e];
    consider(w, shape_deviation(planned[s], actual[s]), tube.external[k][e], robot.shapes[s].name);
  }
  for (std::size_t p = 0; p < robot.self_pairs.size(); ++p) {
    const auto [a, b] = robot.self_pairs[p];
    // Either shape's frame gives a valid bound; the smaller is kept.
    const double b_from_a =
        shape_deviation(planned[b], moved_with_body(actual[b], robot.shapes[a].body, actual_fs, planned_fs));
    const double a_from_b =
        shape_deviation(planned[a], moved_with_body(actual[a], robot.shapes[b].body, actual_fs, planned_fs));
    consider(w, std::min(b_from_a, a_from_b), tube.self[k][p],
             robot.shapes[a].name + "/" + robot.shapes[b].name);
  }
  return w;
}

}  // namespace knotspan
