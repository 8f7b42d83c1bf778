#pragma once
// A set of plants that differ from the planner's model the way a real arm does: what it carries, its links'
// masses and inertias, its joints' friction and rotor inertia, the controller's delay and its encoders'
// noise. `verify --plant SPEC|FILE` runs a plan on plants drawn from such a set while the controller keeps the
// nominal model (sim/plant_study.hpp).
//
// Every axis is an interval; a single number is a fixed value (an interval of width 0). The set is a box, and
// the nominal model is the point where every perturbation is 0 (scale 0, see scaled()):
//   payload  kg          the payload actually carried (replaces the declared one), at
//   com      m           each coordinate of its centre of mass within +-com of the declared one (TCP frame)
//   inertia  fraction    every link's mass and rotational inertia scaled by 1 + u, u in [-inertia, inertia]
//                        (one u per link in a sample; one u for all links in a corner)
//   viscous  N m s/rad   viscous friction on every joint (MuJoCo's dof_damping)
//   coulomb  N m         dry friction on every joint (MuJoCo's dof_frictionloss)
//   armature kg m^2      reflected rotor inertia added on every joint (MuJoCo's dof_armature)
//   delay    ms          the controller acts on the state this long ago (whole physics steps)
//   noise    rad         standard deviation of the encoders' noise on every measured joint position
#include <string>
#include <vector>

namespace knotspan {

struct Interval {
  double lo = 0.0, hi = 0.0;
  bool varies() const { return hi > lo; }
  bool operator==(const Interval& o) const { return lo == o.lo && hi == o.hi; }
};

struct PlantSet {
  Interval payload_kg;  ///< empty (lo = hi = 0) and not given: the declared payload, unchanged
  bool payload_given = false;
  double com_m = 0.0;
  double inertia = 0.0;
  Interval viscous_nms, coulomb_nm, armature_kgm2, delay_ms;
  double noise_rad = 0.0;
  std::string source;  ///< the SPEC text or the file it was read from, for reports
};

/// The largest corner count a set may have (2^axes that vary; docs/cli.md, "Bounds"): each corner is one
/// physics run per margin step.
inline constexpr int kMaxPlantCorners = 256;
inline constexpr double kMaxPlantPayload_kg = 100.0;
inline constexpr double kMaxPlantDelay_ms = 100.0;

/// `key=VALUE[,key=VALUE...]`, VALUE a number or LO..HI; keys as above, each at most once. InputError naming
/// `field` (e.g. --plant) and the key.
PlantSet parse_plant_set(const std::string& spec, const std::string& field);
/// The same keys as a YAML mapping (formats::plant_set()), each a number or [lo, hi].
PlantSet read_plant_set(const std::string& file);
/// --plant's argument: a file if one exists at that path, else a SPEC.
PlantSet plant_set_argument(const std::string& text, const std::string& field);

/// InputError naming `file`/`field` unless every interval is finite with lo <= hi, masses, frictions, rotor
/// inertias and delays are >= 0 (payload <= kMaxPlantPayload_kg, delay <= kMaxPlantDelay_ms), inertia in
/// [0, 0.9], com and noise >= 0, and the corners number at most kMaxPlantCorners.
void check_plant_set(const PlantSet& s, const std::string& file, const std::string& field);

/// The set with every perturbation times `scale` (payload, com, inertia, frictions, armature, delay, noise):
/// scale 0 is the nominal model, 1 the set itself.
PlantSet scaled(const PlantSet& s, double scale);

/// The axes that vary, by name (payload, com_x, com_y, com_z, inertia, viscous, coulomb, armature, delay).
std::vector<std::string> varying_axes(const PlantSet& s);

/// "payload 0..5 kg, com +-0.1 m, inertia +-10 %, ..." for reports.
std::string plant_set_text(const PlantSet& s);

}  // namespace knotspan
