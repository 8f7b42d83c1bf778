#pragma once
// Welding a rigid part (a fixed URDF link, a tool, a payload) into the body it moves with.
#include <Eigen/Core>

#include "planner/robot/robot_model.hpp"

namespace knotspan {

// Adds a part (mass, centre of mass and inertia about it, in the body frame) to a body: the parallel-axis
// theorem about the combined centre of mass.
inline void lump_into(Body& b, double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia_com) {
  const double m_new = b.mass + mass;
  const Eigen::Vector3d com_new = (b.mass * b.com + mass * com) / m_new;
  auto shift = [](double m, const Eigen::Vector3d& d) {
    return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  };
  b.inertia_com = b.inertia_com + shift(b.mass, b.com - com_new) + inertia_com + shift(mass, com - com_new);
  b.mass = m_new;
  b.com = com_new;
}

}  // namespace knotspan
