#pragma once
// One time-optimal planning problem, immutable once built: robot, scene, spline basis tables at the samples,
// boundary states and the limits (true and tightened). The optimisation vector z is
//   z[j * (K - 6) + (k - 3)] = c_{k, j} for the mutable control points k = 3 .. K - 4 of joint j
//   (mutable_controls(); 3 = kBoundaryControls),
//   z[N_z - 1] = T.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "planner/problem/sample_basis.hpp"
#include "planner/problem/sample_evaluation.hpp"
#include "planner/request/boundary_state.hpp"
#include "planner/request/plan_request.hpp"
#include "planner/request/problem_options.hpp"
#include "planner/spline/control_range.hpp"
#include "planner/spline/trajectory.hpp"

namespace knotspan {

class TrajectoryProblem {
 public:
  // Throws InputError for K too small for the degree, non-positive sample counts, or bad boundary states.
  // The world (or robot and scene) must outlive the problem.
  TrajectoryProblem(const World& world, const BoundaryState& start, const BoundaryState& goal,
                    const ProblemOptions& options);
  explicit TrajectoryProblem(const PlanRequest& request);
  // For a robot and scene held apart (e.g. a re-solve of another problem's): the robot must stand on the
  // scene's base pose as a World puts it (std::invalid_argument otherwise — two sources of truth otherwise).
  TrajectoryProblem(const RobotModel& robot, const Scene& scene, const BoundaryState& start,
                    const BoundaryState& goal, const ProblemOptions& options);

  const RobotModel& robot() const { return *robot_; }
  const Scene& scene() const { return *scene_; }
  const ProblemOptions& options() const { return options_; }
  const BSplineBasis& basis() const { return basis_; }
  const BoundaryState& start() const { return start_; }
  const BoundaryState& goal() const { return goal_; }
  const SampleContext& context() const { return context_; }
  const RowLayout& layout() const { return context_.layout; }

  int dof() const { return robot_->dof(); }
  ControlRange mutable_controls() const { return knotspan::mutable_controls(basis_.num_control()); }
  int num_mutable() const { return mutable_controls().size(); }
  int num_z() const { return num_mutable() * dof() + 1; }
  int t_index() const { return num_z() - 1; }
  int z_index(int joint, int control) const { return joint * num_mutable() + (control - kBoundaryControls); }
  bool is_mutable(int control) const { return mutable_controls().contains(control); }
  int num_samples() const { return static_cast<int>(samples_.size()); }
  int num_spans() const { return basis_.num_spans(); }
  int rows_per_sample() const { return layout().rows(); }
  const std::vector<SampleBasis>& samples() const { return samples_; }

  const LimitSet& solver_limits() const { return solver_limits_; }
  const LimitSet& true_limits() const { return true_limits_; }
  // Shapes whose start or goal clearance is already inside the requested margins (reported, margin reduced).
  const std::vector<std::string>& notes() const { return notes_; }

  // Control points (K x dof) for z, and their T-derivative (non-zero only in boundary rows).
  void control_points(const double* z, Eigen::MatrixXd& C, Eigen::MatrixXd* dC_dT = nullptr) const;
  SplineTrajectory trajectory(const double* z) const;
  // z from a trajectory with the same basis (inverse of control_points on the mutable entries).
  std::vector<double> z_from(const SplineTrajectory& traj) const;

  // Sample state from control points and a basis table.
  void sample_state(const Eigen::MatrixXd& C, double T, const SampleBasis& b, SampleState& s) const;
  SampleBasis basis_at(double u) const;

  std::string row_name(int row) const;  // e.g. "torque[elbow_joint]", "clearance[wrist_3]"

 private:
  // --robust: the worst-plant torque rows (context_.robust) and their reserved limits.
  void make_robust(const RobustSpec& spec, const BoundaryState& start, const BoundaryState& goal);

  const RobotModel* robot_;
  const Scene* scene_;
  ProblemOptions options_;
  BSplineBasis basis_;
  BoundaryState start_, goal_;
  SampleContext context_;
  std::vector<SampleBasis> samples_;
  LimitSet solver_limits_, true_limits_;
  std::vector<std::string> notes_;
};

}  // namespace knotspan
