#pragma once
// Rotation by `angle` about a unit axis (Rodrigues' formula), cheaper than Eigen::AngleAxis in the hot loop
// of forward kinematics. A template over the angle's scalar so that the forward-mode derivatives of RNEA
// rotate with exactly the same formula (the axis stays a plain constant of the model).
#include <Eigen/Core>
#include <cmath>

namespace knotspan {

template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> axis_rotation(const Eigen::Vector3d& k, const Scalar& angle) {
  using std::cos;
  using std::sin;
  const Scalar c = cos(angle), s = sin(angle), v = Scalar(1.0) - c;
  Eigen::Matrix<Scalar, 3, 3> r;
  r << c + k.x() * k.x() * v, k.x() * k.y() * v - k.z() * s, k.x() * k.z() * v + k.y() * s,  //
      k.y() * k.x() * v + k.z() * s, c + k.y() * k.y() * v, k.y() * k.z() * v - k.x() * s,   //
      k.z() * k.x() * v - k.y() * s, k.z() * k.y() * v + k.x() * s, c + k.z() * k.z() * v;
  return r;
}

}  // namespace knotspan
