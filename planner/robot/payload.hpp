#pragma once
// The payload an arm carries at its TCP (a grasped part, a tool not described by a tool file): a rigid mass
// with its centre of mass in the TCP frame (the TCP link's axes, origin at the TCP point) and its inertia
// about that centre. Declared by --payload, a scene's robot.payload or Python's payload=, it loads the joints
// in planning (lumped into the TCP's body, so RNEA carries it) and in MuJoCo (a body welded at the TCP), and
// every trajectory.json and report records it: a verdict is for the payload it names.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace knotspan {

class RobotModel;
class YamlField;

struct Payload {
  double mass_kg = 0.0;  ///< 0: none declared
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();            ///< in the TCP frame
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();     ///< about the centre of mass, TCP axes
  bool declared() const { return mass_kg > 0.0; }
  bool operator==(const Payload& o) const {
    return mass_kg == o.mass_kg && com_m == o.com_m && inertia_kgm2 == o.inertia_kgm2;
  }
  bool operator!=(const Payload& o) const { return !(*this == o); }
};

/// The values MASS[,CX,CY,CZ[,IXX,IYY,IZZ,IXY,IXZ,IYZ]] (kg, m, kg m^2): a point mass at the TCP, or at
/// (CX, CY, CZ), or with its inertia too. Held to check_payload; InputError naming `field`.
Payload payload_from_values(const std::vector<double>& values, const std::string& file, const std::string& field);
/// The same from the command line's comma-separated text.
Payload parse_payload(const std::string& text, const std::string& field);
/// A scene's robot.payload: {mass, center_of_mass, inertia}; InputError naming the field.
Payload read_payload(const YamlField& f);
/// InputError naming `file` and `field` unless the mass is in [0, kMaxLinkMass_kg], the centre of mass finite
/// and within 10 m of the TCP, and the inertia a rigid body's (rigid_inertia.hpp).
void check_payload(const Payload& p, const std::string& file, const std::string& field);

/// "none declared", or "2 kg at [0, 0, 0.05] m (TCP frame)[, inertia diag [..] kg m^2]".
std::string payload_text(const Payload& p);
/// The ten numbers payload_from_values reads: mass, centre of mass, ixx, iyy, izz, ixy, ixz, iyz.
std::vector<double> payload_values(const Payload& p);

/// Lumps the payload into the TCP's body of `model` (after its tool: the TCP the tool moved) and records it in
/// model.payload. A model takes one payload; InputError if it already has one.
void attach_payload(const Payload& p, RobotModel& model);

}  // namespace knotspan
