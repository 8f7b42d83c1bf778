#pragma once
// Pickling Robot and Scene by content: the state holds the bytes of every file the model was read from (and a
// robot's payload), so it unpickles to the same model on a machine without those files (file_bundle.hpp).
#include <pybind11/pybind11.h>

#include <memory>

#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"

namespace knotspan::python {

/// Bumped when a state's layout changes; an unpickler refuses any other.
inline constexpr int kModelPickleFormat = 1;

pybind11::dict robot_state(const RobotModel& robot);
std::shared_ptr<RobotModel> robot_from_state(const pybind11::dict& state);

pybind11::dict scene_state(const Scene& scene);
std::shared_ptr<Scene> scene_from_state(const pybind11::dict& state);

/// A scene from YAML text (the format of a scene file): relative file names in it (meshes, clouds, robot
/// files) are resolved against base_dir (empty: the working directory), then it is written into this process's
/// private folder and loaded from there. Errors name "Scene.from_yaml" and the field.
std::shared_ptr<Scene> scene_from_yaml(const std::string& text, const std::string& base_dir);

}  // namespace knotspan::python
