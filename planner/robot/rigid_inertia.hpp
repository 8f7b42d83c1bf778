#pragma once
// The rule every rigid part's inertia obeys (a URDF link, a tool, a payload), checked where each is read.
#include <Eigen/Core>
#include <string>

namespace knotspan {

class YamlField;

// Empty if `inertia_com` (about the centre of mass, kg m^2) is a rigid body's: symmetric, entries within
// kMaxLinkInertia_kgm2, positive semi-definite, principal moments satisfying the triangle inequality
// (MuJoCo refuses anything else, so the planner must too); else what is wrong, for a message.
std::string rigid_inertia_problem(const Eigen::Matrix3d& inertia_com);

// An inertia as tool files and scenes write it, {ixx, iyy, izz[, ixy, ixz, iyz]} (kg m^2, about the centre
// of mass; absent products are 0), held to rigid_inertia_problem; InputError naming the field.
Eigen::Matrix3d read_rigid_inertia(const YamlField& f);

// Empty if `mass_kg` is in [0, kMaxLinkMass_kg]; else what is wrong.
std::string mass_problem(double mass_kg);

}  // namespace knotspan
