#include "planner/robot/rigid_inertia.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "planner/robot/robot_model.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/yaml_reader.hpp"

namespace knotspan {

std::string rigid_inertia_problem(const Eigen::Matrix3d& I) {
  for (int i = 0; i < 9; ++i)
    if (!std::isfinite(I.data()[i]) || std::abs(I.data()[i]) > kMaxLinkInertia_kgm2)
      return number_text(I.data()[i]) + " kg m^2 is outside [-" + number_text(kMaxLinkInertia_kgm2) + ", " +
             number_text(kMaxLinkInertia_kgm2) + "]";
  if (!I.isApprox(I.transpose(), 1e-12)) return "not symmetric";
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  const double tol = 1e-12 * std::max(1.0, m.cwiseAbs().maxCoeff());
  if (m.minCoeff() < -tol) return "not positive semi-definite (principal moments " + number_text(m[0]) + ")";
  if (m[0] + m[1] < m[2] - tol) return "principal moments violate the triangle inequality (a + b >= c)";
  return "";
}

Eigen::Matrix3d read_rigid_inertia(const YamlField& f) {
  auto get = [&](const char* k, bool required) { return required || f.has(k) ? f[k].as_number() : 0.0; };
  const double ixx = get("ixx", true), iyy = get("iyy", true), izz = get("izz", true);
  const double ixy = get("ixy", false), ixz = get("ixz", false), iyz = get("iyz", false);
  Eigen::Matrix3d I;
  I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  const std::string problem = rigid_inertia_problem(I);
  if (!problem.empty()) f.fail(problem);
  return I;
}

std::string mass_problem(double mass_kg) {
  if (mass_kg >= 0.0 && mass_kg <= kMaxLinkMass_kg) return "";
  return number_text(mass_kg) + " kg is not a mass in [0, " + number_text(kMaxLinkMass_kg) + "] kg";
}

}  // namespace knotspan
