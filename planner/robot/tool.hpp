#pragma once
// A tool (gripper, spindle, camera) bolted to a link of the arm: its own file, so one tool fits any robot.
// Attached by RobotModel::load, it becomes one more link (named after the tool) welded to its mount link:
// the TCP moves to the tool's TCP point, its mass is lumped into the mount link's body (RNEA torques carry
// the payload), and its capsules, spheres and boxes join the robot's collision shapes.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "planner/robot/robot_shape.hpp"

namespace knotspan {

class YamlField;

struct ToolShape {
  std::string name;                                                            ///< unique within the tool
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero(), p2 = Eigen::Vector3d::Zero();  ///< in the tool frame
  double radius = 0.0;
  bool is_sphere = false;
  RobotShapeKind kind = RobotShapeKind::kCapsule;
  /// A box (kind kBox): centre, axes and half extents in the tool frame.
  Eigen::Vector3d box_center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d box_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

struct Tool {
  std::string name;  ///< also the name of the tool's link; must not be a link of the robot
  std::string file;  ///< where it was read from
  /// The link it is mounted on; empty: the robot's TCP link (the flange, e.g. the UR's tool0).
  std::string mount_link;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< tool frame in the mount link's frame
  Eigen::Vector3d tcp = Eigen::Vector3d::Zero();           ///< tool centre point, in the tool frame
  double mass = 0.0;                                       ///< kg; 0: a massless tool
  Eigen::Vector3d com = Eigen::Vector3d::Zero();           ///< in the tool frame
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();   ///< about the com, tool frame axes, kg m^2
  std::vector<ToolShape> shapes;                           ///< at least one

  /// Reads a tool file. Throws InputError naming the file and field for a missing field, a bad number, a
  /// non-physical inertia (not symmetric positive semi-definite, or violating the triangle inequality), a
  /// non-positive radius or half extent, or an unknown key.
  static Tool load(const std::string& file);
};

/// URDF's rpy: fixed-axis roll about x, then pitch about y, then yaw about z (R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy);

}  // namespace knotspan
