#include "planner/problem/trajectory_problem.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "planner/robot/robust_torque.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"

namespace knotspan {

namespace {

BSplineBasis make_basis(const ProblemOptions& o) {
  check_problem_options(o);
  return BSplineBasis(o.degree, o.num_control);
}

}  // namespace

TrajectoryProblem::TrajectoryProblem(const World& world, const BoundaryState& start,
                                     const BoundaryState& goal, const ProblemOptions& options)
    : TrajectoryProblem(world.robot(), world.scene(), start, goal, options) {}

TrajectoryProblem::TrajectoryProblem(const PlanRequest& r)
    : TrajectoryProblem((r.world ? *r.world : throw std::invalid_argument("PlanRequest without a world")),
                        r.start, r.goal, r.problem) {}

TrajectoryProblem::TrajectoryProblem(const RobotModel& robot, const Scene& scene, const BoundaryState& start,
                                     const BoundaryState& goal, const ProblemOptions& options)
    : robot_(&robot),
      scene_(&scene),
      options_(options),
      basis_(make_basis(options)),
      start_(start),
      goal_(goal) {
  if (!stands_on(robot, scene))
    throw std::invalid_argument("TrajectoryProblem: robot " + robot.name +
                                " does not stand on the base pose of scene " + scene.file +
                                " (load them as a World)");
  const int n = robot.dof();
  if (start.q.size() != n || start.qd.size() != n || start.qdd.size() != n)
    throw_input_error("", "start", "expected " + std::to_string(n) + " joint values");
  if (goal.q.size() != n || goal.qd.size() != n || goal.qdd.size() != n)
    throw_input_error("", "goal", "expected " + std::to_string(n) + " joint values");
  check_state(robot, start, "", "start");
  check_state(robot, goal, "", "goal");
  context_ = SampleContext{
      &robot, &scene,
      RowLayout{n, static_cast<int>(robot.external_shapes.size()), robot.has_jerk_limits() ? n : 0,
                robot.has_torque_rate_limits() ? n : 0},
      options.backend};

  const int spans = basis_.num_spans(), per = options.samples_per_span;
  for (int s = 0; s < spans; ++s)
    for (int k = 0; k < per; ++k) samples_.push_back(basis_at((s + (k + 0.5) / per) / spans));

  // The true limits, and the solver's: tightened, never tighter than what the boundary states already need.
  LimitSet& t = true_limits_;
  t = knotspan::true_limits(robot, options.safety_margin_m);
  LimitSet& s = solver_limits_;
  s = tightened_limits(robot, t, options.solver_limit_scale, start, goal);
  if (options.robust.enabled()) make_robust(options.robust, start, goal);
  const ClearanceReport c0 = clearance(robot, scene, start.q.data(), options.backend);
  const ClearanceReport c1 = clearance(robot, scene, goal.q.data(), options.backend);
  auto fit = [&](double boundary, double& solver_min, double& true_min, const std::string& what) {
    const double wanted = options.safety_margin_m + options.solver_clearance_margin_m;
    if (boundary >= wanted) {
      solver_min = wanted;
      return;
    }
    std::ostringstream os;
    os.precision(3);
    if (boundary < options.safety_margin_m) {
      true_min = boundary;
      solver_min = boundary;
      os << what << ": boundary clearance " << boundary * 1e3 << " mm is below the safety margin; requiring "
         << boundary * 1e3 << " mm";
    } else {
      solver_min = options.safety_margin_m + 0.5 * (boundary - options.safety_margin_m);
      os << what << ": boundary clearance " << boundary * 1e3
         << " mm is inside the solver margin; solver uses " << solver_min * 1e3 << " mm";
    }
    notes_.push_back(os.str());
  };
  if (!robot.self_pairs.empty())
    fit(std::min(c0.self.distance, c1.self.distance), s.self_min_m, t.self_min_m, "self-collision");
  for (int e = 0; e < context_.layout.n_external; ++e)
    fit(std::min(c0.external[e].distance, c1.external[e].distance), s.external_min_m[e], t.external_min_m[e],
        robot.shapes[robot.external_shapes[e]].name);
}

void TrajectoryProblem::make_robust(const RobustSpec& spec, const BoundaryState& start, const BoundaryState& goal) {
  const RobotModel& robot = *robot_;
  context_.robust = std::make_shared<const RobustSet>(robust_set(robot, spec, "robust"));
  // The worst plant's torque against what is left of each limit once friction and the feedback's headroom are
  // reserved; the solver's copy is tightened as tightened_limits does, by the same rule at the boundary
  // states (their worst torque, which no plan can change).
  const int n = robot.dof();
  JointVector tau0(n), tau1(n);
  robust_torques(robot, *context_.robust, start.q.data(), start.qd.data(), start.qdd.data(), tau0.data());
  robust_torques(robot, *context_.robust, goal.q.data(), goal.qd.data(), goal.qdd.data(), tau1.data());
  for (int j = 0; j < n; ++j) {
    true_limits_.tau_max[j] = robust_torque_limit(true_limits_.tau_max[j], spec);
    solver_limits_.tau_max[j] = std::max({options_.solver_limit_scale * true_limits_.tau_max[j],
                                          1.0001 * std::abs(tau0[j]), 1.0001 * std::abs(tau1[j])});
  }
  notes_.push_back("robust: torque" + std::string(layout().has_torque_rate() ? " and torque-rate" : "") +
                   " rows hold for every plant of " + robust_spec_text(spec) + " (torque limits x" +
                   number_text(1.0 - spec.headroom) + " - " + number_text(spec.friction_Nm) + " N m)");
}

SampleBasis TrajectoryProblem::basis_at(double u) const { return sample_basis(basis_, u); }

void TrajectoryProblem::control_points(const double* z, Eigen::MatrixXd& C, Eigen::MatrixXd* dC_dT) const {
  const int K = basis_.num_control(), n = dof();
  const double T = z[t_index()];
  BoundaryControl bc = boundary_control(basis_, start_, goal_, T);
  C.resize(K, n);
  const int B = kBoundaryControls;
  for (int j = 0; j < n; ++j) {
    for (int r = 0; r < B; ++r) {
      C(r, j) = bc.value(r, j);
      C(K - B + r, j) = bc.value(B + r, j);
    }
    for (int k : mutable_controls()) C(k, j) = z[z_index(j, k)];
  }
  if (dC_dT) {
    dC_dT->setZero(K, n);
    for (int j = 0; j < n; ++j)
      for (int r = 0; r < B; ++r) {
        (*dC_dT)(r, j) = bc.d_dT(r, j);
        (*dC_dT)(K - B + r, j) = bc.d_dT(B + r, j);
      }
  }
}

SplineTrajectory TrajectoryProblem::trajectory(const double* z) const {
  SplineTrajectory t;
  t.basis = basis_;
  t.duration = z[t_index()];
  control_points(z, t.control);
  return t;
}

std::vector<double> TrajectoryProblem::z_from(const SplineTrajectory& traj) const {
  std::vector<double> z(num_z());
  for (int j = 0; j < dof(); ++j)
    for (int k : mutable_controls()) z[z_index(j, k)] = traj.control(k, j);
  z[t_index()] = traj.duration;
  return z;
}

void TrajectoryProblem::sample_state(const Eigen::MatrixXd& C, double T, const SampleBasis& b,
                                     SampleState& s) const {
  const int n = dof(), p = basis_.degree();
  const double inv_t = 1.0 / T, inv_t2 = inv_t * inv_t;
  for (int j = 0; j < n; ++j) {
    double v0, v1, v2;
    b.combine(C, j, p, v0, v1, v2);
    s.q[j] = v0;
    s.qd[j] = v1 * inv_t;
    s.qdd[j] = v2 * inv_t2;
  }
  if (!layout().needs_jerk()) return;
  const double inv_t3 = inv_t2 * inv_t;
  for (int j = 0; j < n; ++j) s.qddd[j] = b.combine_third(C, j, p) * inv_t3;
}

std::string TrajectoryProblem::row_name(int row) const {
  const RowFamily f = row_family(layout(), row);
  const int member = family_member(layout(), row);
  const std::string name = family_name(f);
  if (member < 0) return name;  // TCP speed, self collision: one row each
  if (f == RowFamily::kCollision)
    return name + "[" + robot_->shapes[robot_->external_shapes[member]].name + "]";
  return name + "[" + robot_->bodies[member].joint_name + "]";
}

}  // namespace knotspan
