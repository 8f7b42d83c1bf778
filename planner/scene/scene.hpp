#pragma once
// The environment: named obstacles in the world and where the robot's base stands.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "planner/robot/payload.hpp"
#include "planner/geometry/mesh.hpp"
#include "planner/geometry/shapes.hpp"
#include "planner/geometry/voxel_map.hpp"

namespace knotspan {

enum class ObstacleKind { kBox, kSphere, kCapsule, kCylinder, kMesh, kOccupancy };

struct Obstacle {
  std::string name;
  ObstacleKind kind = ObstacleKind::kBox;
  Box box;
  Sphere sphere;
  Capsule capsule;
  Cylinder cylinder;
  Mesh mesh;              ///< in the world frame
  std::string mesh_file;  ///< resolved path it was read from
  /// Occupied voxels of an OctoMap or a binned point cloud (one obstacle, however many voxels: the hierarchy
  /// inside finds the nearest, and the scene's broad phase sees one bounding box).
  VoxelMap voxels;
  std::string occupancy_file;  ///< resolved path it was read from
  /// Bounding sphere for the broad phase.
  Eigen::Vector3d bound_center = Eigen::Vector3d::Zero();
  double bound_radius = 0.0;
};

struct Scene {
  std::string name;
  std::string file;  ///< where it was loaded from
  /// The robot the scene was written for (robot: urdf/side/srdf, relative to the scene file), resolved; empty
  /// when the scene names none (then it is robot-agnostic and only gives the base pose).
  std::string robot_urdf, robot_side, robot_srdf;
  /// The tool the robot carries in this scene (robot.tool, relative to the scene file), resolved; empty: none
  /// named. Robot-independent like every tool file, so it also applies to a robot-agnostic scene's robot; it
  /// is only a path here (the scene does not read tools: planner/robot does, and the CLI names robot.tool of
  /// this file in any error of it).
  std::string robot_tool;
  /// The payload the robot carries here (robot.payload; payload.hpp); mass 0: none declared.
  Payload robot_payload;
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();
  std::vector<Obstacle> obstacles;

  /// A knotspan scene YAML, or a MoveIt planning scene (moveit_scene.hpp). Throws InputError naming the file
  /// and field.
  static Scene load(const std::string& file);
  int obstacle_index(const std::string& name) const;
};

/// Fills the bounding sphere of an obstacle from its shape.
void update_bound(Obstacle& o);

/// "box", "sphere", "capsule", "cylinder", "mesh" or "occupancy".
const char* kind_name(ObstacleKind k);

}  // namespace knotspan
