#pragma once
// Primitive shapes of the collision model, all in one (world) frame.
#include <Eigen/Core>

namespace knotspan {

// A segment [a, b] swept by a sphere of the given radius. a == b is a sphere.
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// Oriented box: rotation maps box-frame vectors to the world; half_extents along the box's own axes.
struct Box {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

// Solid circular cylinder: axis through `center` along the unit `axis`, flat caps at +-half_length.
struct Cylinder {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double radius = 0.0;
  double half_length = 0.0;
};

}  // namespace knotspan
