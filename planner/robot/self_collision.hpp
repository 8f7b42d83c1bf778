#pragma once
// The robot against itself: its collision shapes (capsules, boxes) placed in the world by FK, and the worst distance over
// the SRDF-enabled shape pairs. Nothing here knows about a scene (robot-vs-scene clearance: world/clearance).
#include <array>

#include "planner/geometry/distance.hpp"
#include "planner/robot/kinematics.hpp"
#include "planner/robot/robot_shape.hpp"

namespace knotspan {

using ShapeArray = std::array<RobotShape, kMaxShapes>;

void world_shapes(const RobotModel& model, const FrameState& fs, ShapeArray& out);
RobotShape world_shape(const RobotModel& model, const FrameState& fs, int shape);

// Signed distance between two robot shapes (distance.hpp's conventions: point_a on a, normal moves a away).
DistanceResult distance(const RobotShape& a, const RobotShape& b);
double distance_value(const RobotShape& a, const RobotShape& b);

struct SelfDistance {
  double distance = 1e9;
  int pair = -1;  // index into model.self_pairs
};
SelfDistance self_distance(const RobotModel& model, const ShapeArray& shapes);

}  // namespace knotspan
