// plan(), replan() and knotspan.Plan. The request is assembled exactly as `knotspan plan` does it
// (apps/plan_run.cpp), so the same seed and options give the same trajectory as the CLI.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <optional>
#include <sstream>

#include "planner/io/model_provenance.hpp"
#include "planner/io/ros_joint_trajectory.hpp"
#include "planner/io/trajectory_io.hpp"
#include "planner/io/urscript_servoj.hpp"
#include "planner/problem/trajectory_problem.hpp"
#include "planner/solve/planner.hpp"
#include "planner/spline/sampled_trajectory.hpp"
#include "planner/util/errors.hpp"
#include "planner/world/clearance.hpp"
#include "python/src/bindings.hpp"
#include "python/src/interruptible.hpp"
#include "python/src/numpy_convert.hpp"
#include "python/src/plan_pickle.hpp"
#include "python/src/plan_result.hpp"

namespace py = pybind11;

namespace knotspan::python {

namespace {

struct PyPlanArrays {
  InArray start, goal;
  std::optional<InArray> start_qd, start_qdd, goal_qd, goal_qdd;
};

BoundaryState boundary(const RobotModel& robot, const InArray& q, const std::optional<InArray>& qd,
                       const std::optional<InArray>& qdd, const std::string& name) {
  BoundaryState s = BoundaryState::at_rest(from_array(q, robot.dof(), name));
  if (qd) s.qd = from_array(*qd, robot.dof(), name + "_qd");
  if (qdd) s.qdd = from_array(*qdd, robot.dof(), name + "_qdd");
  check_state(robot, s, "", name);
  return s;
}

// The CLI's check (apps/cli_common.cpp): a boundary in collision is bad input, not a failed plan.
void check_collision_free(const RobotModel& robot, const Scene& scene, const BoundaryState& s,
                          const std::string& what) {
  ClearanceReport r = clearance(robot, scene, s.q.data());
  std::ostringstream os;
  if (r.min_external < 0.0) {
    const CollisionShape& shape = robot.shapes[robot.external_shapes[r.min_external_index]];
    os << "is in collision: " << shape.name << " (link " << shape.link_name << ") penetrates obstacle '"
       << scene.obstacles[r.external[r.min_external_index].obstacle].name << "' by " << -r.min_external * 1e3
       << " mm";
    throw_input_error("", what, os.str());
  }
  if (r.self.pair >= 0 && r.self.distance < 0.0) {
    const auto& [a, b] = robot.self_pairs[r.self.pair];
    os << "is in self-collision: " << robot.shapes[a].name << " and " << robot.shapes[b].name
       << " overlap by " << -r.self.distance * 1e3 << " mm";
    throw_input_error("", what, os.str());
  }
}

PlanOptions plan_options(const std::string& method, const std::string& solver, const std::string& guess,
                         std::uint64_t seed, double time_limit, int restarts, int attempt_threads,
                         int coarse_control, const std::string& restoration) {
  PlanOptions o;
  o.solver.method = parse_method(method);
  o.solver.solver = parse_solver(solver);
  o.guess = parse_guess(guess);
  o.seed = seed;
  o.time_limit_s = time_limit;
  o.restarts = restarts;
  o.threads = attempt_threads;
  o.coarse_control = coarse_control;
  o.restoration = parse_restoration(restoration);  // an explicit "ipopt" where it cannot act: plan() rejects it
  // The C++ bounds (plan_options.hpp), named by the keywords, before any work.
  static const PlanOptionNames kKeywords{
      "restarts", "attempt_threads", "coarse_control", "max evaluations", "time_limit", "ftol", "xtol"};
  check_plan_options(o, kKeywords);
  return o;
}

// `problem` with the robust= argument's spec, when one is given (InputError naming robust otherwise).
ProblemOptions with_robust(ProblemOptions problem, const std::string& robust) {
  if (!robust.empty()) problem.robust = parse_robust_spec(robust, "robust");
  return problem;
}

// previous: null for plan(), the plan to warm-start from for replan().
PlanResult run_plan(const RobotModel& loaded, const Scene& scene, const PyPlanArrays& req,
                    const ProblemOptions& problem_options, const PlanOptions& options,
                    const std::string& method, const PlanResult* previous) {
  // Each call plans in its own World (robot and scene copies, the robot standing on the scene's base):
  // concurrent plans share nothing mutable, and the problem's pointers stay valid for the whole call.
  const World world(loaded, scene);
  const RobotModel& robot = world.robot();
  PlanResult r;
  r.record.start = boundary(robot, req.start, req.start_qd, req.start_qdd, "start");
  r.record.goal = boundary(robot, req.goal, req.goal_qd, req.goal_qdd, "goal");
  r.record.models = provenance_of(robot.files, scene.file);
  r.record.joint_names = robot.joint_names();
  r.record.payload = robot.payload;
  r.record.robust = problem_options.robust;
  r.record.method = method;
  r.record.task_name = "python";
  // After the numpy reads, the long part: on a thread of its own, stopped by Ctrl-C (interruptible.hpp).
  std::atomic<bool> cancel{false};
  PlanOptions cancellable = options;
  cancellable.solver.cancel = &cancel;
  r.plan = interruptible(cancel, [&] {
    check_collision_free(robot, scene, r.record.start, "start");
    check_collision_free(robot, scene, r.record.goal, "goal");
    const PlanRequest request(world, r.record.start, r.record.goal, problem_options, cancellable);
    if (!previous) return plan(request);
    const TrajectoryProblem problem(request);
    // From the whole Plan when it was planned here (the sqp solver then reuses its model and active set);
    // a plan loaded from JSON has only its trajectory.
    return replan(problem, request.plan, previous->plan);
  });
  r.has_verdict = true;
  return r;
}

py::tuple sample(const PlanResult& r, double rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) throw_input_error("", "rate", "must be positive");
  const SplineTrajectory& tr = r.plan.trajectory;
  const double T = tr.duration;
  // At least both ends; the last sample is exactly T. As many as a trajectory CSV may hold, at most.
  const double samples = std::max(2.0, std::ceil(T * rate_hz) + 1.0);
  if (samples > kMaxTrajectorySamples)
    throw_input_error("", "rate",
                      std::to_string(rate_hz) + " Hz gives " +
                          std::to_string(static_cast<long long>(samples)) +
                          " samples of this plan, above the largest supported " +
                          std::to_string(kMaxTrajectorySamples) + " (kMaxTrajectorySamples)");
  const auto n = static_cast<py::ssize_t>(samples);
  const py::ssize_t dof = tr.dof();
  py::array_t<double> t(n), q({n, dof}), qd({n, dof}), qdd({n, dof});
  double* pt = t.mutable_data();
  double *pq = q.mutable_data(), *pqd = qd.mutable_data(), *pqdd = qdd.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) {
      pt[i] = i == n - 1 ? T : T * static_cast<double>(i) / static_cast<double>(n - 1);
      tr.evaluate(pt[i], pq + i * dof, pqd + i * dof, pqdd + i * dof);
    }
  }
  return py::make_tuple(t, q, qd, qdd);
}

py::dict stats_dict(const PlanStats& s) {
  py::dict d;
  d["n_eval"] = s.n_eval;
  d["compute_s"] = s.compute_s;
  d["constraint_s"] = s.constraint_s;
  d["gradient_s"] = s.gradient_s;
  d["solver_s"] = s.solver_s;
  d["qp_s"] = s.qp_s;
  d["sqp_iterations"] = s.sqp_iterations;
  d["qp_iterations"] = s.qp_iterations;
  d["attempts"] = s.attempts;
  d["solver_rows"] = s.solver_rows;
  d["solver"] = s.solver;
  d["solver_status"] = s.solver_status;
  return d;
}

py::object kkt_object(const KktCertificate& k) {
  if (!k.evaluated) return py::none();
  py::dict d;
  d["holds"] = k.holds;
  d["stationarity"] = k.stationarity;
  d["stationarity_tol"] = k.stationarity_tol;
  d["complementarity"] = k.complementarity;
  d["complementarity_tol"] = k.complementarity_tol;
  d["primal"] = k.primal;
  d["primal_tol"] = k.primal_tol;
  d["active_rows"] = k.active_rows;
  d["bound_active"] = k.bound_active;
  return std::move(d);
}

}  // namespace

void bind_plan(py::module_& m) {
  py::class_<PlanResult, std::shared_ptr<PlanResult>>(
      m, "Plan", "A plan: the spline, its verdict against the true limits, statistics and the trajectory.json record.")
      .def_property_readonly("success", [](const PlanResult& r) { return r.plan.success; })
      .def_property_readonly("success_loose", [](const PlanResult& r) { return r.plan.success_loose; })
      .def_property_readonly("duration", [](const PlanResult& r) { return r.plan.trajectory.duration; })
      .def_property_readonly("dof", [](const PlanResult& r) { return r.plan.trajectory.dof(); })
      .def_property_readonly("failure_reason", [](const PlanResult& r) { return r.plan.failure_reason; })
      .def_property_readonly("notes", [](const PlanResult& r) { return r.plan.notes; })
      .def_property_readonly("max_violation", [](const PlanResult& r) { return r.plan.check.max_violation; })
      .def_property_readonly("min_clearance",
                             [](const PlanResult& r) { return r.plan.check.min_clearance_m; })
      .def_property_readonly("timing_margin", [](const PlanResult& r) { return r.plan.timing.value; })
      .def_property_readonly("status", [](const PlanResult& r) { return std::string(to_string(r.plan.status)); },
                             "OPTIMAL, FEASIBLE, LIMIT_VIOLATED, TIME_LIMIT, CANCELLED or NON_FINITE (docs/status.md)")
      .def_property_readonly("kkt", [](const PlanResult& r) { return kkt_object(r.plan.kkt); },
                             "the KKT certificate's residuals beside their tolerances; None: not checked")
      .def_property_readonly("duration_lower_bound",
                             [](const PlanResult& r) { return r.plan.duration_bound.lower_s; },
                             "T_lb (s): no motion within the true limits between the boundary states is shorter")
      .def_property_readonly("duration_ratio", [](const PlanResult& r) { return r.plan.duration_ratio; },
                             "duration / duration_lower_bound")
      .def_property_readonly("duration_bound",
                             [](const PlanResult& r) {
                               py::dict d;
                               d["lower_s"] = r.plan.duration_bound.lower_s;
                               d["binding"] = r.plan.duration_bound.binding;
                               d["joint_s"] = r.plan.duration_bound.joint_s;
                               d["tcp_s"] = r.plan.duration_bound.tcp_s;
                               return d;
                             })
      .def_property_readonly("restoration_used", [](const PlanResult& r) { return r.plan.restoration_used; })
      .def_property_readonly("worst_margins", [](const PlanResult& r) { return r.plan.check.family_worst; })
      .def_property_readonly("worst_constraint",
                             [](const PlanResult& r) {
                               const WorstConstraint& w = r.plan.check.worst;
                               py::dict d;
                               d["name"] = w.name;
                               d["obstacle"] = w.obstacle;
                               d["time_s"] = w.time_s;
                               d["value"] = w.value;
                               return d;
                             })
      .def_property_readonly("stats", [](const PlanResult& r) { return stats_dict(r.plan.stats); })
      .def_property_readonly("method", [](const PlanResult& r) { return r.record.method; })
      .def_property_readonly("joint_names", [](const PlanResult& r) { return r.record.joint_names; })
      .def("sample", &sample, py::arg("rate") = 1000.0,
           "(t, q, qd, qdd) at `rate` Hz from 0 to duration inclusive; q etc. are (n, dof); at most 300,000 "
           "samples (kMaxTrajectorySamples).")
      .def("to_json", &to_json, "The trajectory.json text (the CLI's format).")
      .def(
          "to_csv",
          [](const PlanResult& r, double rate) {
            check_csv_rate(rate, "rate");
            return trajectory_csv_text(r.plan.trajectory, r.record.joint_names, rate);
          },
          py::arg("rate") = 1000.0, "The command stream as CSV, t,<joint>_q,_qd,_qdd at `rate` Hz.")
      .def(
          "to_ros2",
          [](const PlanResult& r, double rate) {
            check_csv_rate(rate, "rate");
            return ros_joint_trajectory_text(r.plan.trajectory, r.record.joint_names, rate, "");
          },
          py::arg("rate") = 100.0, "A trajectory_msgs/JointTrajectory as YAML (ros2 topic echo's form).")
      .def(
          "to_urscript",
          [](const PlanResult& r, double rate, double lookahead_time, double gain) {
            ServojOptions o;
            o.rate_hz = rate;
            o.lookahead_time_s = lookahead_time;
            o.gain = gain;
            check_servoj_options(o);
            return urscript_servoj_text(r.plan.trajectory, r.record.joint_names, o,
                                        r.record.task_name.empty() ? "plan" : r.record.task_name);
          },
          py::arg("rate") = 500.0, py::arg("lookahead_time") = 0.1, py::arg("gain") = 300.0,
          "A URScript program of servoj targets (6 joints).")
      .def_static("from_json", &from_json, py::arg("text"))
      // Field by field (plan_pickle.hpp), so that plans return from dask workers whole.
      .def(py::pickle([](const PlanResult& r) { return plan_state(r); },
                      [](const py::dict& state) { return std::make_shared<PlanResult>(plan_from_state(state)); }))
      .def("__repr__", [](const PlanResult& r) {
        std::ostringstream os;
        os << "<knotspan.Plan " << (r.plan.success ? "success" : "failed") << ", duration "
           << r.plan.trajectory.duration << " s>";
        return os.str();
      });

  m.def(
      "resolved_solver",
      [](const std::string& solver, const std::string& guess) {
        return std::string(solver_name(resolved_solver(parse_solver(solver), parse_guess(guess))));
      },
      py::arg("solver"), py::arg("guess"),
      "The solver plan() uses for these option values: 'auto' is 'sqp' with guess 'default' and 'slsqp' with "
      "guess 'paper'.");

  m.def(
      "plan",
      [](const RobotModel& robot, const Scene& scene, InArray start, InArray goal,
         std::optional<InArray> start_qd, std::optional<InArray> start_qdd, std::optional<InArray> goal_qd,
         std::optional<InArray> goal_qdd, const std::string& method, const std::string& solver,
         const std::string& guess, std::uint64_t seed, double time_limit, int restarts, int attempt_threads,
         int coarse_control, const std::string& restoration, const ProblemOptions& given,
         const std::string& robust) {
        const PlanOptions options = plan_options(method, solver, guess, seed, time_limit, restarts,
                                                 attempt_threads, coarse_control, restoration);
        const ProblemOptions problem = with_robust(given, robust);
        return std::make_shared<PlanResult>(
            run_plan(robot, scene, PyPlanArrays{start, goal, start_qd, start_qdd, goal_qd, goal_qdd}, problem,
                     options, method, nullptr));
      },
      py::arg("robot"), py::arg("scene"), py::arg("start"), py::arg("goal"), py::kw_only(),
      py::arg("start_qd") = py::none(), py::arg("start_qdd") = py::none(), py::arg("goal_qd") = py::none(),
      py::arg("goal_qdd") = py::none(), py::arg("method") = "spdup3", py::arg("solver") = "auto",
      py::arg("guess") = "default", py::arg("seed") = 1, py::arg("time_limit") = PlanOptions{}.time_limit_s,
      py::arg("restarts") = PlanOptions{}.restarts, py::arg("attempt_threads") = 1,
      py::arg("coarse_control") = PlanOptions{}.coarse_control, py::arg("restoration") = "auto",
      py::arg("problem") = ProblemOptions{}, py::arg("robust") = "",
      "Time-optimal trajectory from start to goal (rest unless *_qd/*_qdd are given). robust: the CLI's "
      "--robust spec (ProblemOptions.robust; given, it replaces problem's). coarse_control: with "
      "the "
      "sqp and the default guess, a problem with at least 1.25 x this many control points is first solved "
      "with "
      "half of them (down to this many) and refined from that plan; 0 solves directly (the CLI's "
      "--coarse-control). restoration: 'auto', 'ipopt' or 'none' (the CLI's --restoration: with solver='sqp' "
      "and guess='paper', a plan whose samples miss a row is solved again from a point IPOPT reaches from "
      "the "
      "same guess; 'ipopt' anywhere else is an InputError). time_limit bounds the whole call. The GIL is "
      "released "
      "while planning, and Ctrl-C stops the plan and raises KeyboardInterrupt within 0.2 s.");

  m.def(
      "replan",
      [](const RobotModel& robot, const Scene& scene, const PlanResult& previous, InArray start, InArray goal,
         std::optional<InArray> start_qd, std::optional<InArray> start_qdd, std::optional<InArray> goal_qd,
         std::optional<InArray> goal_qdd, const std::string& method, const std::string& solver,
         const std::string& guess, std::uint64_t seed, double time_limit, int restarts, int attempt_threads,
         int coarse_control, const std::string& restoration, const ProblemOptions& given,
         const std::string& robust) {
        const PlanOptions options = plan_options(method, solver, guess, seed, time_limit, restarts,
                                                 attempt_threads, coarse_control, restoration);
        const ProblemOptions problem = with_robust(given, robust);
        return std::make_shared<PlanResult>(
            run_plan(robot, scene, PyPlanArrays{start, goal, start_qd, start_qdd, goal_qd, goal_qdd}, problem,
                     options, method, &previous));
      },
      py::arg("robot"), py::arg("scene"), py::arg("previous"), py::arg("start"), py::arg("goal"),
      py::kw_only(), py::arg("start_qd") = py::none(), py::arg("start_qdd") = py::none(),
      py::arg("goal_qd") = py::none(), py::arg("goal_qdd") = py::none(), py::arg("method") = "spdup3",
      py::arg("solver") = "auto", py::arg("guess") = "default", py::arg("seed") = 1,
      py::arg("time_limit") = PlanOptions{}.time_limit_s, py::arg("restarts") = PlanOptions{}.restarts,
      py::arg("attempt_threads") = 1, py::arg("coarse_control") = PlanOptions{}.coarse_control,
      py::arg("restoration") = "auto", py::arg("problem") = ProblemOptions{}, py::arg("robust") = "",
      "Warm start (C++ replan()): solves from `previous` carried over to the new start and goal; plan() with "
      "these options when that fails. With solver='sqp' a plan made in this process also passes its "
      "quasi-Newton model and active set. The GIL is released while planning, and Ctrl-C stops it and raises "
      "KeyboardInterrupt within 0.2 s.");
}

}  // namespace knotspan::python
