#pragma once
// The robot against itself: its collision capsules placed in the world by FK, and the worst distance over
// the SRDF-enabled shape pairs. Nothing here knows about a scene (robot-vs-scene clearance: world/clearance).
#include <array>

#include "planner/geometry/distance.hpp"
#include "planner/robot/kinematics.hpp"

namespace knotspan {

using ShapeArray = std::array<Capsule, kMaxShapes>;

void world_shapes(const RobotModel& model, const FrameState& fs, ShapeArray& out);
Capsule world_shape(const RobotModel& model, const FrameState& fs, int shape);

struct SelfDistance {
  double distance = 1e9;
  int pair = -1;  // index into model.self_pairs
};
SelfDistance self_distance(const RobotModel& model, const ShapeArray& shapes);

}  // namespace knotspan
