#include "python/src/plan_pickle.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <functional>
#include <type_traits>

#include "planner/robot/robust_set.hpp"
#include "planner/util/errors.hpp"

namespace py = pybind11;

namespace knotspan::python {

namespace {

struct PlanField {
  std::string name;
  std::function<py::object(const PlanResult&)> get;
  std::function<void(PlanResult&, py::handle)> set;
};

// A member that pybind11 casts as it is (bool, number, string, vector, map).
template <class Access>
PlanField member(std::string name, Access access) {
  using T = std::decay_t<decltype(access(std::declval<PlanResult&>()))>;
  return {std::move(name), [access](const PlanResult& r) { return py::cast(access(const_cast<PlanResult&>(r))); },
          [access](PlanResult& r, py::handle v) { access(r) = py::cast<T>(v); }};
}

std::vector<double> to_vector(const JointVector& v) { return {v.data(), v.data() + v.size()}; }
JointVector to_joints(py::handle h) {
  const auto v = py::cast<std::vector<double>>(h);
  if (v.size() > static_cast<std::size_t>(kMaxJoints))
    throw_input_error("", "pickle", "a joint vector of " + std::to_string(v.size()) + " values");
  JointVector j(static_cast<int>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) j[static_cast<int>(i)] = v[i];
  return j;
}

template <class Access>
PlanField joints(std::string name, Access access) {
  return {std::move(name), [access](const PlanResult& r) { return py::cast(to_vector(access(const_cast<PlanResult&>(r)))); },
          [access](PlanResult& r, py::handle v) { access(r) = to_joints(v); }};
}

template <class Access>
PlanField recorded(std::string name, Access access) {
  return {std::move(name),
          [access](const PlanResult& r) {
            const RecordedFile& f = access(const_cast<PlanResult&>(r));
            return py::object(py::make_tuple(f.path, f.hash));
          },
          [access](PlanResult& r, py::handle v) {
            const auto t = py::cast<std::pair<std::string, std::string>>(v);
            access(r) = RecordedFile{t.first, t.second};
          }};
}

py::object trajectory_state(const SplineTrajectory& t) {
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(t.control.rows()));
  for (Eigen::Index k = 0; k < t.control.rows(); ++k)
    for (Eigen::Index q = 0; q < t.control.cols(); ++q) rows[k].push_back(t.control(k, q));
  py::dict d;
  d["degree"] = t.basis.degree();
  d["duration_s"] = t.duration;
  d["dof"] = t.control.cols();
  d["control"] = rows;
  return std::move(d);
}

void set_trajectory(SplineTrajectory& t, py::handle h) {
  const auto d = py::cast<py::dict>(h);
  const auto rows = py::cast<std::vector<std::vector<double>>>(d["control"]);
  const auto dof = py::cast<Eigen::Index>(d["dof"]);
  for (const auto& row : rows)
    if (static_cast<Eigen::Index>(row.size()) != dof)
      throw_input_error("", "pickle", "trajectory.control: a row of " + std::to_string(row.size()) +
                                          " values in a trajectory of " + std::to_string(dof) + " joints");
  t.basis = BSplineBasis(py::cast<int>(d["degree"]), static_cast<int>(rows.size()));
  t.duration = py::cast<double>(d["duration_s"]);
  t.control.resize(static_cast<Eigen::Index>(rows.size()), dof);
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (Eigen::Index q = 0; q < dof; ++q) t.control(static_cast<Eigen::Index>(k), q) = rows[k][q];
}

// Every field that makes a Plan, in one place: add a row for a new one.
const std::vector<PlanField>& plan_fields() {
  static const std::vector<PlanField> fields = [] {
    std::vector<PlanField> f;
    f.push_back({"trajectory", [](const PlanResult& r) { return trajectory_state(r.plan.trajectory); },
                 [](PlanResult& r, py::handle v) { set_trajectory(r.plan.trajectory, v); }});
    f.push_back(member("has_verdict", [](PlanResult& r) -> auto& { return r.has_verdict; }));
    f.push_back(member("success", [](PlanResult& r) -> auto& { return r.plan.success; }));
    f.push_back(member("success_loose", [](PlanResult& r) -> auto& { return r.plan.success_loose; }));
    f.push_back(member("z", [](PlanResult& r) -> auto& { return r.plan.z; }));
    f.push_back(member("failure_reason", [](PlanResult& r) -> auto& { return r.plan.failure_reason; }));
    f.push_back(member("notes", [](PlanResult& r) -> auto& { return r.plan.notes; }));
    // PlanStats
    f.push_back(member("stats.n_eval", [](PlanResult& r) -> auto& { return r.plan.stats.n_eval; }));
    f.push_back(member("stats.compute_s", [](PlanResult& r) -> auto& { return r.plan.stats.compute_s; }));
    f.push_back(member("stats.constraint_s", [](PlanResult& r) -> auto& { return r.plan.stats.constraint_s; }));
    f.push_back(member("stats.gradient_s", [](PlanResult& r) -> auto& { return r.plan.stats.gradient_s; }));
    f.push_back(member("stats.solver_s", [](PlanResult& r) -> auto& { return r.plan.stats.solver_s; }));
    f.push_back(member("stats.qp_s", [](PlanResult& r) -> auto& { return r.plan.stats.qp_s; }));
    f.push_back(member("stats.sqp_iterations", [](PlanResult& r) -> auto& { return r.plan.stats.sqp_iterations; }));
    f.push_back(member("stats.qp_iterations", [](PlanResult& r) -> auto& { return r.plan.stats.qp_iterations; }));
    f.push_back(member("stats.attempts", [](PlanResult& r) -> auto& { return r.plan.stats.attempts; }));
    f.push_back(member("stats.solver_rows", [](PlanResult& r) -> auto& { return r.plan.stats.solver_rows; }));
    f.push_back(member("stats.solver", [](PlanResult& r) -> auto& { return r.plan.stats.solver; }));
    f.push_back(member("stats.solver_status", [](PlanResult& r) -> auto& { return r.plan.stats.solver_status; }));
    // FeasibilityReport
    f.push_back(member("check.success", [](PlanResult& r) -> auto& { return r.plan.check.success; }));
    f.push_back(member("check.success_loose", [](PlanResult& r) -> auto& { return r.plan.check.success_loose; }));
    f.push_back(member("check.finite", [](PlanResult& r) -> auto& { return r.plan.check.finite; }));
    f.push_back(member("check.timed_out", [](PlanResult& r) -> auto& { return r.plan.check.timed_out; }));
    f.push_back(member("check.max_violation", [](PlanResult& r) -> auto& { return r.plan.check.max_violation; }));
    f.push_back(member("check.min_clearance_m", [](PlanResult& r) -> auto& { return r.plan.check.min_clearance_m; }));
    f.push_back(member("check.family_worst", [](PlanResult& r) -> auto& { return r.plan.check.family_worst; }));
    f.push_back(member("check.worst.name", [](PlanResult& r) -> auto& { return r.plan.check.worst.name; }));
    f.push_back(member("check.worst.obstacle", [](PlanResult& r) -> auto& { return r.plan.check.worst.obstacle; }));
    f.push_back(member("check.worst.time_s", [](PlanResult& r) -> auto& { return r.plan.check.worst.time_s; }));
    f.push_back(member("check.worst.value", [](PlanResult& r) -> auto& { return r.plan.check.worst.value; }));
    f.push_back(member("check.worst.is_clearance", [](PlanResult& r) -> auto& { return r.plan.check.worst.is_clearance; }));
    // Standing (plan_status.hpp, kkt_certificate.hpp, duration_lower_bound.hpp)
    f.push_back({"status", [](const PlanResult& r) { return py::object(py::str(to_string(r.plan.status))); },
                 [](PlanResult& r, py::handle v) {
                   const std::optional<PlanStatus> s = parse_plan_status(py::cast<std::string>(v));
                   if (!s) throw_input_error("", "pickle: status", "unknown status '" + py::cast<std::string>(v) + "'");
                   r.plan.status = *s;
                 }});
    f.push_back(member("kkt.evaluated", [](PlanResult& r) -> auto& { return r.plan.kkt.evaluated; }));
    f.push_back(member("kkt.holds", [](PlanResult& r) -> auto& { return r.plan.kkt.holds; }));
    f.push_back(member("kkt.stationarity", [](PlanResult& r) -> auto& { return r.plan.kkt.stationarity; }));
    f.push_back(member("kkt.stationarity_tol", [](PlanResult& r) -> auto& { return r.plan.kkt.stationarity_tol; }));
    f.push_back(member("kkt.complementarity", [](PlanResult& r) -> auto& { return r.plan.kkt.complementarity; }));
    f.push_back(member("kkt.complementarity_tol", [](PlanResult& r) -> auto& { return r.plan.kkt.complementarity_tol; }));
    f.push_back(member("kkt.primal", [](PlanResult& r) -> auto& { return r.plan.kkt.primal; }));
    f.push_back(member("kkt.primal_tol", [](PlanResult& r) -> auto& { return r.plan.kkt.primal_tol; }));
    f.push_back(member("kkt.active_rows", [](PlanResult& r) -> auto& { return r.plan.kkt.active_rows; }));
    f.push_back(member("kkt.bound_active", [](PlanResult& r) -> auto& { return r.plan.kkt.bound_active; }));
    f.push_back(member("kkt.not_checked", [](PlanResult& r) -> auto& { return r.plan.kkt.not_checked; }));
    f.push_back(member("kkt_check_s", [](PlanResult& r) -> auto& { return r.plan.kkt_check_s; }));
    f.push_back(member("duration_bound.lower_s", [](PlanResult& r) -> auto& { return r.plan.duration_bound.lower_s; }));
    f.push_back(member("duration_bound.binding", [](PlanResult& r) -> auto& { return r.plan.duration_bound.binding; }));
    f.push_back(member("duration_bound.joint_s", [](PlanResult& r) -> auto& { return r.plan.duration_bound.joint_s; }));
    f.push_back(member("duration_bound.tcp_s", [](PlanResult& r) -> auto& { return r.plan.duration_bound.tcp_s; }));
    f.push_back(member("duration_ratio", [](PlanResult& r) -> auto& { return r.plan.duration_ratio; }));
    f.push_back(member("restoration_used", [](PlanResult& r) -> auto& { return r.plan.restoration_used; }));
    // TimingMargin
    f.push_back(member("timing.value", [](PlanResult& r) -> auto& { return r.plan.timing.value; }));
    f.push_back(member("timing.row", [](PlanResult& r) -> auto& { return r.plan.timing.row; }));
    f.push_back(member("timing.time_s", [](PlanResult& r) -> auto& { return r.plan.timing.time_s; }));
    // TrajectoryRecord (its trajectory is the Plan's)
    f.push_back(member("record.joint_names", [](PlanResult& r) -> auto& { return r.record.joint_names; }));
    f.push_back(joints("record.start.q", [](PlanResult& r) -> auto& { return r.record.start.q; }));
    f.push_back(joints("record.start.qd", [](PlanResult& r) -> auto& { return r.record.start.qd; }));
    f.push_back(joints("record.start.qdd", [](PlanResult& r) -> auto& { return r.record.start.qdd; }));
    f.push_back(joints("record.goal.q", [](PlanResult& r) -> auto& { return r.record.goal.q; }));
    f.push_back(joints("record.goal.qd", [](PlanResult& r) -> auto& { return r.record.goal.qd; }));
    f.push_back(joints("record.goal.qdd", [](PlanResult& r) -> auto& { return r.record.goal.qdd; }));
    f.push_back(member("record.method", [](PlanResult& r) -> auto& { return r.record.method; }));
    f.push_back(member("record.task_name", [](PlanResult& r) -> auto& { return r.record.task_name; }));
    f.push_back(member("record.models.recorded", [](PlanResult& r) -> auto& { return r.record.models.recorded; }));
    f.push_back(recorded("record.models.urdf", [](PlanResult& r) -> auto& { return r.record.models.urdf; }));
    f.push_back(recorded("record.models.side", [](PlanResult& r) -> auto& { return r.record.models.side; }));
    f.push_back(recorded("record.models.srdf", [](PlanResult& r) -> auto& { return r.record.models.srdf; }));
    f.push_back(recorded("record.models.tool", [](PlanResult& r) -> auto& { return r.record.models.tool; }));
    f.push_back(recorded("record.models.scene", [](PlanResult& r) -> auto& { return r.record.models.scene; }));
    f.push_back(member("record.models.legacy_robot", [](PlanResult& r) -> auto& { return r.record.models.legacy_robot; }));
    f.push_back(member("record.models.legacy_scene", [](PlanResult& r) -> auto& { return r.record.models.legacy_scene; }));
    f.push_back({"record.payload",
                 [](const PlanResult& r) {
                   return py::cast(r.record.payload.declared() ? payload_values(r.record.payload)
                                                               : std::vector<double>{});
                 },
                 [](PlanResult& r, py::handle v) {
                   const auto values = py::cast<std::vector<double>>(v);
                   r.record.payload = values.empty() ? Payload{} : payload_from_values(values, "", "pickle");
                 }});
    f.push_back({"record.robust", [](const PlanResult& r) { return py::cast(robust_spec_text(r.record.robust)); },
                 [](PlanResult& r, py::handle v) {
                   const auto text = py::cast<std::string>(v);
                   r.record.robust = text.empty() ? RobustSpec{} : parse_robust_spec(text, "pickle: record.robust");
                 }});
    f.push_back(member("record.solver", [](PlanResult& r) -> auto& { return r.record.solver; }));
    f.push_back(member("record.solver_status", [](PlanResult& r) -> auto& { return r.record.solver_status; }));
    f.push_back(member("record.compute_s", [](PlanResult& r) -> auto& { return r.record.compute_s; }));
    return f;
  }();
  return fields;
}

}  // namespace

py::dict plan_state(const PlanResult& r) {
  py::dict fields;
  for (const PlanField& f : plan_fields()) fields[py::str(f.name)] = f.get(r);
  py::dict d;
  d["format"] = kPlanPickleFormat;
  d["fields"] = fields;
  return d;
}

PlanResult plan_from_state(const py::dict& d) {
  if (!d.contains("format") || py::cast<int>(d["format"]) != kPlanPickleFormat)
    throw_input_error("", "pickle",
                      "a Plan pickled by another knotspan version (this one reads format " +
                          std::to_string(kPlanPickleFormat) + ")");
  PlanResult r;
  r.plan.failure_reason.clear();
  for (const auto& [key, value] : py::cast<py::dict>(d["fields"])) {
    const auto name = py::cast<std::string>(key);
    const auto it = std::find_if(plan_fields().begin(), plan_fields().end(),
                                 [&](const PlanField& f) { return f.name == name; });
    if (it == plan_fields().end())
      throw_input_error("", "pickle", "unknown Plan field '" + name + "' (pickled by a newer knotspan?)");
    try {
      it->set(r, value);
    } catch (const py::cast_error&) {
      throw_input_error("", "pickle: " + name, "a value of the wrong type");
    }
  }
  return r;
}

}  // namespace knotspan::python
