#pragma once
// Robust plans (--robust, Python robust=): the set of plants a plan's torque rows must hold for. RNEA torque is
// linear in every body's ten inertial parameters pi = (m, m c, I about the body origin), tau = Y(q, qd, qdd) pi,
// so the set is held as an interval box over pi (a centre and a half-width per parameter) and the worst torque
// over it is exact in closed form (robust_torque.hpp). The box encloses every plant of the spec: each
// component's interval is that component's exact range over the spec's plants, so the box may hold more
// plants than the spec (the bound is then conservative) but never fewer.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace knotspan {

class RobotModel;

/// The largest payload CoM radius and friction torque a spec may name: far beyond any real gripper or joint,
/// so only a slip of units (mm for m) is refused.
inline constexpr double kMaxRobustComRadius_m = 10.0;
inline constexpr double kMaxRobustFriction_Nm = 1e5;

/// `--robust payload=LO..HI[,com=R][,inertia=P][,friction=F][,headroom=H]`; a key absent is no uncertainty.
struct RobustSpec {
  bool has_payload = false;     ///< payload=LO..HI given
  double payload_min_kg = 0.0;  ///< LO
  double payload_max_kg = 0.0;  ///< HI
  double com_radius_m = 0.1;    ///< com=R: the payload's CoM is within R of its declared CoM (the TCP if none)
  double inertia_fraction = 0.0;  ///< inertia=P: every link's mass and inertia within +-P of its file's
  double friction_Nm = 0.0;       ///< friction=F: Coulomb torque reserved at every joint
  double headroom = 0.0;          ///< headroom=H: fraction of every torque limit reserved for feedback
  /// Any key given: the problem's torque rows are robust. Default-constructed: plans as before, bit for bit.
  bool enabled() const { return has_payload || inertia_fraction > 0.0 || friction_Nm > 0.0 || headroom > 0.0; }
  bool operator==(const RobustSpec& o) const {
    return has_payload == o.has_payload && payload_min_kg == o.payload_min_kg &&
           payload_max_kg == o.payload_max_kg && com_radius_m == o.com_radius_m &&
           inertia_fraction == o.inertia_fraction && friction_Nm == o.friction_Nm && headroom == o.headroom;
  }
  bool operator!=(const RobustSpec& o) const { return !(*this == o); }
};

/// The spec from its text; InputError naming `field` and the key or value for an unknown or repeated key, a
/// value that is not a number, a bad range (check_robust_spec) or an empty spec.
RobustSpec parse_robust_spec(const std::string& text, const std::string& field);
/// InputError naming `field` unless 0 <= LO <= HI <= kMaxLinkMass_kg, 0 <= R <= kMaxRobustComRadius_m,
/// 0 <= P < 1 (a fraction of 1 or more lets a mass vanish), 0 <= F <= kMaxRobustFriction_Nm, 0 <= H < 1,
/// all finite, and com= only with payload=.
void check_robust_spec(const RobustSpec& spec, const std::string& field);
/// The canonical text parse_robust_spec reads back to the same spec ("" when !enabled()): what
/// trajectory.json and the reports record.
std::string robust_spec_text(const RobustSpec& spec);

/// One body's ten inertial parameters: m, m cx, m cy, m cz, Ixx, Iyy, Izz, Ixy, Ixz, Iyz (inertia about the
/// body origin, body axes).
using InertialParameters = Eigen::Matrix<double, 10, 1>;
inline constexpr int kInertialParameters = 10;

/// The parameters of a body of mass `mass_kg`, CoM `com_m` and inertia `inertia_com` about the CoM.
InertialParameters inertial_parameters(double mass_kg, const Eigen::Vector3d& com_m,
                                       const Eigen::Matrix3d& inertia_com);

struct RobustSet {
  RobustSpec spec;
  std::vector<InertialParameters> centre;      ///< per body (RobotModel::bodies), payload included
  std::vector<InertialParameters> half_width;  ///< per body, >= 0
};

/// The box of `spec` around `robot`: every body's parameters (its links and tool, without the declared
/// payload) +-inertia_fraction, the payload's added at the TCP body. With payload=, the payload is any mass
/// in [LO, HI] with its CoM within com_radius_m of the declared payload's CoM (the TCP when none is declared)
/// and, with a declared payload, the declared inertia scaled by mass / declared mass; InputError naming
/// `field` if a declared payload's mass is outside [LO, HI] (the plan would be for another payload). Without
/// payload= the declared payload is known exactly.
/// InputError naming `field` also if friction and headroom leave a joint no torque (robust_torque_limit <= 0).
RobustSet robust_set(const RobotModel& robot, const RobustSpec& spec, const std::string& field);

/// (1 - headroom) effort - friction: what the worst plant's torque may reach at a joint of limit `effort_Nm`.
double robust_torque_limit(double effort_Nm, const RobustSpec& spec);

}  // namespace knotspan
