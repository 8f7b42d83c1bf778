#include "planner/world/world.hpp"

#include <utility>

namespace knotspan {

World::World(RobotModel robot, Scene scene) : robot_(std::move(robot)), scene_(std::move(scene)) {
  robot_.base_pose = scene_.base_pose;
}

World World::load(const RobotFiles& robot, const std::string& scene_file) {
  Scene scene = Scene::load(scene_file);
  return World(RobotModel::load(robot), std::move(scene));
}

bool stands_on(const RobotModel& robot, const Scene& scene) {
  return robot.base_pose.matrix() == scene.base_pose.matrix();
}

}  // namespace knotspan
