#pragma once
// Trajectory files: trajectory.json (the spline itself, with its provenance) and trajectory.csv (a dense
// sampling that any tool or controller can replay).
#include <limits>
#include <string>
#include <vector>

#include "planner/io/atomic_file.hpp"
#include "planner/io/model_provenance.hpp"
#include "planner/io/plan_status_json.hpp"
#include "planner/robot/robust_set.hpp"
#include "planner/solve/plan.hpp"

namespace knotspan {

/// The file names of a plan in its output folder.
inline constexpr const char* kTrajectoryJsonFile = "trajectory.json";
inline constexpr const char* kTrajectoryCsvFile = "trajectory.csv";

struct TrajectoryRecord {
  SplineTrajectory trajectory;
  std::vector<std::string> joint_names;
  BoundaryState start, goal;
  std::string method;
  ModelProvenance models;  ///< written as `robot` {urdf, side, srdf} and `scene`, each {path, hash}
  std::string task_name;
  Payload payload;  ///< planned for; written as `payload` (null: none)
  /// The --robust spec planned for (robust_spec_text); written as `robust` (null: the nominal plant only).
  RobustSpec robust;
  /// Read back from the `solver` block of a planned file (written from the Plan, not from these); empty and
  /// NaN when the file has none.
  std::string solver, solver_status;
  double compute_s = std::numeric_limits<double>::quiet_NaN();
  /// Status, KKT certificate, duration bound and restoration use of a planned file (present false: none).
  PlanStanding standing;
};

/// The sampling rates trajectory.csv accepts, in Hz: a controller replays it at up to a few kHz; far above,
/// the file only grows (about 0.2 MB per second of motion per kHz for six joints).
inline constexpr double kMaxCsvRateHz = 10000.0;
/// InputError naming `field` unless 0 < rate_hz <= kMaxCsvRateHz.
void check_csv_rate(double rate_hz, const std::string& field);

/// The files' contents, for a caller that stages them (output_folder.hpp).
std::string trajectory_json_text(const TrajectoryRecord& record, const Plan* plan);
/// trajectory.csv: t,<joint>_q...,<joint>_qd...,<joint>_qdd... at rate_hz (command_times.hpp).
std::string trajectory_csv_text(const SplineTrajectory& traj, const std::vector<std::string>& joints,
                                double rate_hz = 1000.0);
/// Each written atomically (atomic_file.hpp): a failure leaves nothing half-written; OutputError.
void write_trajectory_json(const std::string& path, const TrajectoryRecord& record, const Plan* plan);
/// trajectory_csv_text() written atomically; OutputError.
void write_trajectory_csv(const std::string& path, const SplineTrajectory& traj,
                          const std::vector<std::string>& joints, double rate_hz = 1000.0);

/// How closely the recorded boundary states must match the spline's ends (relative, with 1 as the least scale:
/// rad, rad/s, rad/s^2).
inline constexpr double kBoundaryAgreement = 1e-9;

/// Throws InputError naming the file and field for any malformed content: an unknown, duplicate or missing key
/// (formats::trajectory()), an unknown `format`, or recorded boundary states that are not the spline's ends
/// (kBoundaryAgreement).
TrajectoryRecord read_trajectory_json(const std::string& path);

}  // namespace knotspan
