#pragma once
// A plan run on many plants (sim/plant_set.hpp) under one controller (sim/controller.hpp) that keeps the
// nominal model: the nominal plant, every corner of the set's box and N random samples, each judged by the
// verifier on what a robot stops on (below); then the margins, by bisection: the largest scale of the set
// at which every corner still passes, and the largest payload (at the declared centre of mass, nothing else
// perturbed) that still passes.
//
// Judged in every run: commanded torque beyond the limits (saturation), joint position and velocity, TCP
// speed, collisions, tracking (below, also while holding the goal), a Franka-style reflex, MuJoCo's health.
// Tracking is judged by one of two rules (TrackingRule): by default every shape's deviation from the plan
// against the clearance the plan keeps there (clearance_tube.hpp: what makes a deviation matter is how close
// the plan passes, not its size; it also decides collisions, MuJoCo's contacts are off), else the TCP's
// against VerifyOptions::max_tcp_tracking_error (MuJoCo's contacts on). Measured, not judged (unjudged_checks): what compares the plant with
// the model, torque_model, joint_tracking, the simulated joint_acceleration and joint_jerk, the planned
// torque_rate and the goal tolerance, and the command stream (the same on every plant; `verify` judges it).
//
// A run stops at its first violation (as the robot would: a protective stop, a reflex), so a failed run's
// maxima are those up to it.
//
// Deterministic for a seed: a run's plant and its encoder noise depend on (seed, its index) alone, and the
// runs are independent, so the thread count changes only the wall time.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/executor.hpp"
#include "sim/plant.hpp"
#include "sim/verifier.hpp"

namespace knotspan {

enum class TrackingRule {
  kClearance,  ///< tracking_clearance: every shape's deviation below the plan's clearance there
  kTcpBound,   ///< tcp_tracking: the TCP's deviation below VerifyOptions::max_tcp_tracking_error
};
const char* tracking_rule_name(TrackingRule r);  ///< "clearance", "tcp"
/// Whether a run under this rule simulates MuJoCo's contacts: not under the clearance rule, which proves a
/// run contact-free up to its first violation (plant_study.cpp says why), so collisions are its to decide.
bool contacts_simulated(TrackingRule r);
/// InputError naming `field` for another name.
TrackingRule parse_tracking_rule(const std::string& name, const std::string& field);

struct PlantStudyOptions {
  PlantSet set;
  int samples = 100;
  std::uint64_t seed = 1;
  int threads = 0;            ///< 0: the machine's cores
  bool margins = true;
  double max_margin_scale = 4.0;   ///< the set's scale is bisected in [0, this]
  int margin_steps = 6;            ///< bisection steps after the first probe at scale 1
  double max_payload_kg = 25.0;    ///< the payload margin is bisected in [0, this]
  ExecutionOptions execution;      ///< controller, gains, settle time (the plant fields are the study's)
  VerifyOptions verify;            ///< bounds (unjudged_checks and clearance_tube are the study's)
  TrackingRule tracking = TrackingRule::kClearance;
};

inline constexpr const char* kPlantJsonFile = "plant.json";
inline constexpr const char* kPlantCsvFile = "plant.csv";

/// The most runs one study takes besides its margins (docs/cli.md, "Bounds").
inline constexpr int kMaxPlantSamples = 100000;

/// InputError naming the flag (`as_flags`: --samples, --bandwidth-hz, ...; else Python's samples,
/// bandwidth_hz, ...) unless samples is in [0, kMaxPlantSamples], threads >= 0, the bandwidth in (0, 100] Hz,
/// integral action below the bandwidth, margin bounds positive and margin_steps in
/// [0, 30]; and the set (check_plant_set).
void check_plant_study_options(const PlantStudyOptions& o, bool as_flags = true);

struct PlantRun {
  PlantSample plant;
  bool passed = false;
  Violation first;              ///< the earliest violation (check empty when passed)
  int violations = 0;
  double max_tcp_tracking_error_m = 0.0;
  /// With the clearance rule: the largest deviation / planned clearance (1 breaks it) and its shape.
  double max_tracking_clearance_ratio = 0.0;
  std::string tracking_clearance_subject;
  double max_torque_ratio = 0.0;  ///< max |commanded torque| / limit over the joints
  double min_contact_distance_m = 0.0;  ///< NaN where contacts are not simulated (contacts_simulated)
  double wall_s = 0.0;
  double cpu_s = 0.0;  ///< the run's thread CPU time: its cost on a machine that also runs other work
};

struct PlantStudy {
  std::string controller;
  std::string set_text;
  PlantRun nominal;
  std::vector<PlantRun> corners, samples;
  int runs = 0, passed = 0;  ///< nominal, corners and samples
  int worst = -1;            ///< index into corners then samples (corners first): the earliest failure, or
                             ///< when all pass the tightest tracking (the rule's ratio or TCP error)
  bool margins = false;
  double margin_scale = 0.0;       ///< every corner passes at this scale of the set
  bool margin_scale_capped = false;  ///< it passed at max_margin_scale: the margin is at least that
  double margin_payload_kg = 0.0;  ///< the largest payload that passes
  bool margin_payload_capped = false;
  int margin_runs = 0;
  double wall_s = 0.0;
  double cpu_s = 0.0;  ///< the nominal, corner and sample runs' CPU time (not the margins')
  const PlantRun& worst_run() const;
};

/// Progress on stderr-style callbacks: (runs done, runs planned) for the Monte Carlo part.
using PlantProgress = std::function<void(int, int)>;

PlantStudy run_plant_study(const SimModel& model, const JointTrajectory& trajectory,
                           const PlantStudyOptions& options, const PlantProgress& progress = {});

/// A plant model and data of one sim model's structure, for run after run on one thread without allocating.
struct PlantScratch {
  explicit PlantScratch(const SimModel& model) : plant(make_plant_model(model, nominal_plant(model.dof()))), data(model) {}
  PlantModel plant;
  SimData data;
};

/// One run on one plant, judged as above (with the clearance rule and no options.verify.clearance_tube, the
/// tube is computed for this call). With `scratch` (of this model) the run is the same, in its buffers.
PlantRun run_on_plant(const SimModel& model, const JointTrajectory& trajectory, const PlantSample& plant,
                      const PlantStudyOptions& options, PlantScratch* scratch = nullptr);

/// plant.json: the options, the set, every run, the margins.
std::string plant_study_json_text(const PlantStudy& study, const PlantStudyOptions& options);
/// plant.csv: one row per run (label, passed, first violation, the perturbation, tracking, torque ratio).
std::string plant_study_csv_text(const PlantStudy& study);

}  // namespace knotspan
