#pragma once
// A MoveIt planning scene (moveit_msgs/PlanningScene as `ros2 topic echo` prints it, YAML) read as a Scene.
//   - Frames: the planning frame is the virtual joint's (robot_state.multi_dof_joint_state.header.frame_id)
//     or else the first object's frame_id; every object is in it or in a child frame that
//     fixed_frame_transforms places in it. The virtual joint's one transform is the robot root's pose in it
//     (Scene::base_pose); without one the root stands at the planning frame's origin.
//   - Obstacles: each collision object's boxes, spheres, cylinders and meshes at object pose * shape pose,
//     named by the object's id (id/k when it has several shapes). Quaternions in MoveIt's x, y, z, w order,
//     normalised; a zero one is refused.
//   - Refused, each with its field: cones and prisms, planes, an octomap with data, attached objects, an
//     operation other than ADD, and a diff (is_diff true): what knotspan cannot check is never dropped.
//   - Not read (the schema says so): the allowed collision matrix (the robot's SRDF filters its own pairs),
//     link padding and scale, colours, the joint state.
#include <string>

#include "planner/scene/scene.hpp"

namespace knotspan {

/// Whether `file` is a planning scene rather than a knotspan scene: a YAML mapping with the key `world`
/// (which no knotspan scene has). False for anything it cannot read; Scene::load then reports that.
bool is_moveit_planning_scene(const std::string& file);

/// Throws InputError naming the file and field.
Scene load_moveit_planning_scene(const std::string& file);

}  // namespace knotspan
