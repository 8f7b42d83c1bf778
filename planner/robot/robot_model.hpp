#pragma once
// The immutable robot: a serial chain of revolute joints read from URDF + side file + SRDF.
// Nothing here is UR5e-specific; every number comes from the three files.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "planner/robot/payload.hpp"
#include "planner/robot/robot_shape.hpp"
#include "planner/robot/tool.hpp"

namespace knotspan {

/// Compile-time bound on the chain length so that per-sample kinematics live in fixed-size storage.
constexpr int kMaxJoints = 8;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
constexpr int kMaxShapes = 16;  ///< collision shapes per robot, for fixed-size per-sample storage
/// The heaviest link and largest inertia entry a robot (or tool) file may give: far beyond any arm's link
/// (an industrial arm's heaviest is a few hundred kg), so only a mistake is refused.
constexpr double kMaxLinkMass_kg = 1e4;
constexpr double kMaxLinkInertia_kgm2 = 1e4;

struct JointLimits {
  double lower = 0.0, upper = 0.0;  ///< rad
  double velocity = 0.0;            ///< rad/s
  double acceleration = 0.0;        ///< rad/s^2 (side file)
  double jerk = 0.0;                ///< rad/s^3 (side file's jerk_limits); 0: none given, no jerk rows
  double torque_rate = 0.0;         ///< N m/s (side file's torque_rate_limits); 0: none given, no rows
  double effort = 0.0;              ///< N m
};

/// What a real joint adds to the links' rigid-body torque (side file `joint_dynamics`, else the URDF's
/// <dynamics damping friction>): tau_joint = RNEA + armature qdd + viscous qd (+ coulomb sign(qd), which the
/// planner keeps as headroom: its torque rows hold RNEA + armature + viscous to effort - coulomb). MuJoCo runs
/// the same numbers as the joint's armature, damping and frictionloss.
struct JointDrive {
  double armature_kgm2 = 0.0;  ///< reflected rotor inertia
  double viscous_nms = 0.0;    ///< N m s/rad
  double coulomb_nm = 0.0;     ///< N m
  bool any() const { return armature_kgm2 != 0.0 || viscous_nms != 0.0 || coulomb_nm != 0.0; }
};

/// One moving body: the child link of a joint, with every link welded to it lumped in.
struct Body {
  std::string joint_name;
  std::string link_name;
  Eigen::Matrix3d origin_rotation = Eigen::Matrix3d::Identity();  ///< parent body frame -> joint frame
  Eigen::Vector3d origin_translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in the joint (= child body) frame
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          ///< in the body frame
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();  ///< about the com, body frame axes
  JointLimits limits;
  JointDrive drive;
};

/// Any URDF link: attached rigidly to a body (-1 = the chain's base link frame).
struct LinkFrame {
  std::string name;
  int body = -1;
  Eigen::Isometry3d in_body = Eigen::Isometry3d::Identity();
};

/// A collision primitive fixed to a body: segment p1-p2 swept by radius (a sphere has p1 == p2), or an
/// oriented box (kind kBox: box_center, box_rotation, half_extents; p1 == p2 == box_center, radius 0).
struct CollisionShape {
  std::string name;
  std::string link_name;
  int link = -1;
  int body = -1;
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero(), p2 = Eigen::Vector3d::Zero();  ///< in the body frame
  double radius = 0.0;
  bool self_only = false;  ///< checked against the robot itself, not the scene
  bool is_sphere = false;
  RobotShapeKind kind = RobotShapeKind::kCapsule;
  Eigen::Vector3d box_center = Eigen::Vector3d::Zero();           ///< in the body frame
  Eigen::Matrix3d box_rotation = Eigen::Matrix3d::Identity();     ///< box axes -> body frame
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
  bool on_tool = false;  ///< one of the attached tool's shapes (link_name is the tool's link)
};

struct RobotFiles {
  std::string urdf, side, srdf;  ///< side and srdf empty: <urdf stem>.collision.yaml, srdf from the side file
  std::string tool;              ///< empty: the tool the side file names (`tool: <file>`), if any
};

class RobotModel {
 public:
  /// Throws InputError naming the file and field for any bad input. `payload` is carried at the TCP (after
  /// the tool; payload.hpp).
  static RobotModel load(const RobotFiles& files, const Payload& payload = Payload{});
  static RobotModel load(const std::string& urdf_path) { return load(RobotFiles{urdf_path, "", "", ""}); }

  int dof() const { return static_cast<int>(bodies.size()); }
  int link_index(const std::string& name) const;  ///< -1 if absent
  int joint_index(const std::string& name) const;
  JointVector lower() const, upper() const, velocity_limit() const, acceleration_limit() const,
      effort_limit() const, jerk_limit() const, torque_rate_limit() const;
  /// The side file gives jerk limits (then for every joint): the problem plans jerk rows.
  bool has_jerk_limits() const { return !bodies.empty() && bodies.front().limits.jerk > 0.0; }
  /// The side file gives torque-rate limits (then for every joint): the problem plans torque-rate rows.
  bool has_torque_rate_limits() const { return !bodies.empty() && bodies.front().limits.torque_rate > 0.0; }
  std::vector<std::string> joint_names() const;

  std::string name;
  RobotFiles files;  ///< as resolved
  std::string base_link, tip_link;
  /// world <- base link: identity as loaded; a World (planner/world/world.hpp) stands the robot on its scene.
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  ///< world frame
  std::vector<Body> bodies;
  std::vector<LinkFrame> links;
  /// With a tool attached, the TCP is the tool's TCP point on the tool's link.
  int tcp_link = -1;
  Eigen::Vector3d tcp_point = Eigen::Vector3d::Zero();  ///< in the tcp link frame
  int tcp_body = -1;
  Eigen::Vector3d tcp_in_body = Eigen::Vector3d::Zero();
  double tcp_speed_limit = 0.0;
  std::vector<CollisionShape> shapes;
  std::vector<int> external_shapes;             ///< indices of shapes checked against the scene
  std::vector<std::pair<int, int>> self_pairs;  ///< shape index pairs checked against each other
  std::vector<std::pair<std::string, std::string>> disabled_link_pairs;  ///< from the SRDF
  std::optional<Tool> tool;  ///< as read from its file (files.tool)
  int tool_link = -1;        ///< the tool's own link in `links`, welded to its mount link
  int tool_mount_link = -1;  ///< the link it is mounted on (the tool file's `link`, or the side file's TCP link)
  Payload payload;           ///< lumped into the TCP's body (payload.hpp)
  /// Where the joints' drive numbers (Body::drive) come from; empty: none given (all zero).
  std::string drive_source;
};

}  // namespace knotspan
