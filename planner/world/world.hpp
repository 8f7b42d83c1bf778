#pragma once
// A robot standing in a scene: the one place where the robot is put on the scene's base pose. Loaded once;
// robot and scene are read-only afterwards, and every problem, plan and simulation built from a World sees
// the same base pose (the scene file is its only source).
#include <string>

#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"

namespace knotspan {

class World {
 public:
  World() = default;
  /// Stands `robot` on `scene.base_pose` (whatever base pose it carried is replaced).
  World(RobotModel robot, Scene scene);
  /// Loads the scene, then the robot on its base pose. Throws InputError naming the file and field.
  static World load(const RobotFiles& robot, const std::string& scene_file);

  const RobotModel& robot() const { return robot_; }
  const Scene& scene() const { return scene_; }

 private:
  RobotModel robot_;
  Scene scene_;
};

/// True when the robot stands on the scene's base pose (as a World puts it).
bool stands_on(const RobotModel& robot, const Scene& scene);

}  // namespace knotspan
