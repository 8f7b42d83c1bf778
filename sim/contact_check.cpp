#include "sim/contact_check.hpp"

#include <limits>

#include "planner/robot/self_collision.hpp"
#include "planner/world/clearance.hpp"

namespace knotspan {

double exact_contact_distance(const SimModel& sim, const FrameState& fs, const mjContact& con) {
  const int shape1 = sim.robot_shape(con.geom1), shape2 = sim.robot_shape(con.geom2);
  const RobotModel& robot = sim.robot();
  if (shape1 >= 0 && shape2 >= 0)
    return distance_value(world_shape(robot, fs, shape1), world_shape(robot, fs, shape2));
  const int shape = shape1 >= 0 ? shape1 : shape2;
  const int obstacle = sim.scene_obstacle(shape1 >= 0 ? con.geom2 : con.geom1);
  if (shape < 0 || obstacle < 0) return std::numeric_limits<double>::quiet_NaN();
  return obstacle_distance(world_shape(robot, fs, shape), sim.scene().obstacles[obstacle]);
}

}  // namespace knotspan
