#pragma once
// One plant of a PlantSet (sim/plant_set.hpp) and the MuJoCo model that simulates it: a copy of the nominal
// SimModel's mjModel with the inertial parameters, joint friction and rotor inertia changed in place (the
// structure, geoms and contacts stay those of the nominal model, so the verifier's index maps still hold).
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/plant_set.hpp"
#include "sim/sim_model.hpp"

namespace knotspan {

struct PlantSample {
  std::string label;                  ///< "nominal", "corner 3", "sample 17", "payload 4.2 kg"
  bool payload_given = false;         ///< false: the declared payload, unchanged
  double payload_kg = 0.0;
  Eigen::Vector3d com_offset_m = Eigen::Vector3d::Zero();  ///< from the declared centre of mass, TCP frame
  std::vector<double> link_scale;     ///< per planner joint's body: 1 + u
  double viscous_nms = 0.0, coulomb_nm = 0.0, armature_kgm2 = 0.0;
  double delay_ms = 0.0;
  double noise_rad = 0.0;
  std::uint64_t noise_seed = 0;       ///< the encoder noise's own stream
};

/// The unperturbed plant (scale 0 of any set) for a robot with `joints` joints.
PlantSample nominal_plant(int joints);

/// The nominal plant carrying `payload_kg` at the declared centre of mass (the payload margin's probe).
PlantSample payload_plant(int joints, double payload_kg);

/// Every corner of the set's box (2^varying_axes, link scales all at -inertia or all at +inertia; fixed
/// values at their value), in a fixed order.
std::vector<PlantSample> plant_corners(const PlantSet& set, int joints, std::uint64_t seed);

/// Sample `index` of the set: every axis uniform in its interval, each link's scale drawn on its own, from a
/// stream seeded by (seed, index) alone, so a sample does not depend on how many are drawn or in what order.
PlantSample plant_sample(const PlantSet& set, int joints, std::uint64_t seed, int index);

/// "payload 3.1 kg at +[0.02, -0.07, 0.01] m, links x[0.93..1.08], viscous 0.5 N m s/rad, delay 2 ms".
std::string plant_sample_text(const PlantSample& p);

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using PlantModel = std::unique_ptr<mjModel, MjModelDeleter>;

/// The nominal model's mjModel with `plant` applied: every planner joint's body's mass and inertia times its
/// scale, the payload carried instead of the declared one (lumped into the body of the TCP link, at the TCP
/// point plus the declared centre of mass plus the offset, with the declared inertia), and per joint
/// dof_damping = viscous, dof_frictionloss = coulomb, dof_armature += armature; then mj_setConst. Throws
/// SimError if MuJoCo cannot copy the model. `scratch` (data of the nominal model's structure, if given) is
/// mj_setConst's workspace instead of a fresh mjData.
PlantModel make_plant_model(const SimModel& nominal, const PlantSample& plant, mjData* scratch = nullptr);
/// The same into `into`, a model of the nominal's structure (e.g. an earlier plant of it), without allocating.
void set_plant_model(mjModel* into, const SimModel& nominal, const PlantSample& plant, mjData* scratch = nullptr);

}  // namespace knotspan
