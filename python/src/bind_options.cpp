// ProblemOptions, VerifyOptions, SimOptions, ExecutionOptions: the C++ option structs, field for field and
// with their defaults, as mutable Python classes. Every assignment (and the keyword constructor) is checked
// at once, so a bad value raises InputError naming the field where it was written, not later inside
// plan()/verify().
#include <pybind11/stl.h>

#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "planner/request/problem_options.hpp"
#include "planner/spline/trajectory.hpp"
#include "planner/util/errors.hpp"
#include "python/src/bindings.hpp"
#include "sim/executor.hpp"
#include "sim/sim_options.hpp"
#include "sim/verifier.hpp"

namespace py = pybind11;

namespace knotspan::python {

namespace {

// The field list of one options class; __init__(**kwargs), __repr__, __eq__ and pickling all read it, so a
// field added here is in all of them.
template <class T>
class OptionsClass {
 public:
  using Check = void (*)(const T&);
  OptionsClass(py::module_& m, const char* name, const char* doc, Check check, T defaults = {})
      : cls_(m, name, doc), check_(check), fields_(std::make_shared<Fields>()), defaults_(defaults) {}

  template <class V>
  OptionsClass& field(const char* name, V T::*member, const char* doc) {
    return field<V>(
        name, [member](const T& o) { return o.*member; }, [member](T& o, V v) { o.*member = v; }, doc);
  }

  // A field with its own conversion (e.g. an enum as its name).
  template <class V>
  OptionsClass& field(const char* name, std::function<V(const T&)> get, std::function<void(T&, V)> set,
                      const char* doc) {
    fields_->names.push_back(name);
    fields_->get[name] = [get](const T& o) { return py::cast(get(o)); };
    fields_->set[name] = [set](T& o, py::handle v) { set(o, v.cast<V>()); };
    const Check check = check_;
    cls_.def_property(
        name, get,
        [set, check](T& o, V v) {
          T changed = o;  // commit only a valid whole
          set(changed, v);
          check(changed);
          o = changed;
        },
        doc);
    return *this;
  }

  void finish() {
    std::shared_ptr<Fields> f = fields_;
    const Check check = check_;
    const T defaults = defaults_;
    const std::string type_name = py::str(cls_.attr("__name__"));
    cls_.def(py::init([f, check, defaults](const py::kwargs& kw) {
               T o = defaults;
               for (const auto& [key, value] : kw) {
                 const std::string k = py::str(key);
                 auto it = f->set.find(k);
                 if (it == f->set.end()) throw py::type_error("unknown option '" + k + "'");
                 it->second(o, value);
               }
               check(o);
               return o;
             }),
             "Keyword arguments set fields; the rest keep the C++ defaults.");
    cls_.def("__repr__", [f, type_name](const T& o) {
      std::ostringstream os;
      os << "knotspan." << type_name << "(";
      for (std::size_t i = 0; i < f->names.size(); ++i)
        os << (i ? ", " : "") << f->names[i] << "=" << std::string(py::repr(f->get.at(f->names[i])(o)));
      os << ")";
      return os.str();
    });
    cls_.def("__eq__", [f](const T& a, const T& b) {
      for (const std::string& n : f->names)
        if (!f->get.at(n)(a).equal(f->get.at(n)(b))) return false;
      return true;
    });
    cls_.attr("__hash__") = py::none();  // mutable
    cls_.def(py::pickle(
        [f](const T& o) {
          py::dict d;
          for (const std::string& n : f->names) d[py::str(n)] = f->get.at(n)(o);
          return d;
        },
        [f, check, defaults](const py::dict& d) {
          T o = defaults;
          for (const auto& [key, value] : d) f->set.at(py::str(key))(o, value);
          check(o);
          return o;
        }));
  }

 private:
  struct Fields {
    std::vector<std::string> names;
    std::map<std::string, std::function<py::object(const T&)>> get;
    std::map<std::string, std::function<void(T&, py::handle)>> set;
  };
  py::class_<T> cls_;
  Check check_;
  std::shared_ptr<Fields> fields_;
  T defaults_;
};

void finite_non_negative(double v, const char* field) {
  if (!(v >= 0.0) || !std::isfinite(v)) throw_input_error("", field, "must be a finite number >= 0");
}
void finite_positive(double v, const char* field) {
  if (!(v > 0.0) || !std::isfinite(v)) throw_input_error("", field, "must be a finite number > 0");
}

// The CLI checks the same bounds on its flags (apps/sim_bridge.cpp); these name the fields.
void check_verify(const VerifyOptions& o) {
  finite_non_negative(o.limit_tolerance, "limit_tolerance");
  finite_non_negative(o.penetration_tolerance, "penetration_tolerance");
  finite_positive(o.max_tcp_tracking_error, "max_tcp_tracking_error");
  finite_positive(o.max_joint_tracking_error, "max_joint_tracking_error");
  finite_positive(o.max_torque_model_error, "max_torque_model_error");
  if (o.csv_stride < 1) throw_input_error("", "csv_stride", "must be at least 1");
}

// SimModel::build refuses the same (as SimError, sim/mjcf_builder.cpp); here they are bad input.
void check_sim(const SimOptions& o) {
  if (!(o.timestep_s > 0.0 && o.timestep_s <= 2e-3))
    throw_input_error("", "timestep_s", "must be in (0, 0.002] s");
  finite_non_negative(o.contact_margin_m, "contact_margin_m");
  for (const auto& [side, name] :
       {std::pair{o.offscreen_width, "offscreen_width"}, std::pair{o.offscreen_height, "offscreen_height"}}) {
    if (side < 1) throw_input_error("", name, "must be positive");
    if (side > kMaxOffscreenSide)
      throw_input_error("", name,
                        std::to_string(side) + " is above the largest supported " +
                            std::to_string(kMaxOffscreenSide) + " pixels (kMaxOffscreenSide)");
  }
}

void check_execution(const ExecutionOptions& o) {
  finite_non_negative(o.settle_time, "settle_time");
  if (o.settle_time > kMaxTrajectoryDuration_s)
    throw_input_error("", "settle_time",
                      std::to_string(o.settle_time) + " s is above the largest supported " +
                          std::to_string(static_cast<int>(kMaxTrajectoryDuration_s)) +
                          " s (kMaxTrajectoryDuration_s; its physics steps count like the trajectory's)");
  finite_positive(o.goal_position_tolerance, "goal_position_tolerance");
  finite_positive(o.goal_velocity_tolerance, "goal_velocity_tolerance");
  finite_positive(o.bandwidth, "bandwidth");
  finite_positive(o.damping_ratio, "damping_ratio");
}

}  // namespace

VerifyOptions python_verify_defaults() {
  VerifyOptions o;
  o.keep_series = false;  // Python asks for the per-step series (Verdict.series) explicitly
  return o;
}

void bind_options(py::module_& m) {
  OptionsClass<ProblemOptions>(
      m, "ProblemOptions", "What is optimised and against which limits (planner/request/problem_options.hpp)",
      &check_problem_options)
      .field("degree", &ProblemOptions::degree, "B-spline degree p (5: quintic)")
      .field("num_control", &ProblemOptions::num_control, "K, control points per joint (CLI -K)")
      .field("samples_per_span", &ProblemOptions::samples_per_span, "constraint samples per knot span")
      .field("safety_margin_m", &ProblemOptions::safety_margin_m, "required clearance, m")
      .field("solver_limit_scale", &ProblemOptions::solver_limit_scale,
             "the solver works against the limits times this, in (0, 1]")
      .field("solver_clearance_margin_m", &ProblemOptions::solver_clearance_margin_m,
             "extra clearance the solver aims for, m")
      .field<std::string>(
          "backend", [](const ProblemOptions& o) { return std::string(distance_backend_name(o.backend)); },
          [](ProblemOptions& o, std::string name) { o.backend = parse_distance_backend(name, "backend"); },
          "distance queries: 'fast' (exact closed forms) or 'fcl' (FCL reference)")
      .field<std::string>(
          "robust", [](const ProblemOptions& o) { return robust_spec_text(o.robust); },
          [](ProblemOptions& o, std::string spec) {
            o.robust = spec.empty() ? RobustSpec{} : parse_robust_spec(spec, "robust");
          },
          "the CLI's --robust: 'payload=LO..HI[,com=R][,inertia=P][,friction=F][,headroom=H]' makes the torque "
          "rows hold for every plant of that set (docs/method.md, Robust plans); '': the nominal plant")
      .finish();

  OptionsClass<VerifyOptions>(m, "VerifyOptions", "The verifier's bounds (sim/verifier.hpp)", &check_verify,
                              python_verify_defaults())
      .field("limit_tolerance", &VerifyOptions::limit_tolerance,
             "relative slack on torque, position, velocity, acceleration and TCP speed limits")
      .field("penetration_tolerance", &VerifyOptions::penetration_tolerance, "contacts deeper count, m")
      .field("max_tcp_tracking_error", &VerifyOptions::max_tcp_tracking_error, "m")
      .field("max_joint_tracking_error", &VerifyOptions::max_joint_tracking_error, "rad")
      .field("max_torque_model_error", &VerifyOptions::max_torque_model_error,
             "bound on |tau_sim - tau_plan| per joint, N m")
      .field("check_settle_phase", &VerifyOptions::check_settle_phase, "also judge the goal-holding steps")
      .field("keep_series", &VerifyOptions::keep_series,
             "keep the per-step series (Verdict.series); False by default in Python, True in C++")
      .field("csv_stride", &VerifyOptions::csv_stride, "keep every n-th step in the series")
      .finish();

  OptionsClass<SimOptions>(m, "SimOptions", "How the MuJoCo model is built (sim/sim_options.hpp)", &check_sim)
      .field("timestep_s", &SimOptions::timestep_s, "physics step, in (0, 0.002] s")
      .field("contact_margin_m", &SimOptions::contact_margin_m, "contacts closer than this are reported, m")
      .field("offscreen_width", &SimOptions::offscreen_width, "largest render width, pixels")
      .field("offscreen_height", &SimOptions::offscreen_height, "largest render height, pixels")
      .finish();

  OptionsClass<ExecutionOptions>(m, "ExecutionOptions", "How the plan is executed (sim/executor.hpp)",
                                 &check_execution)
      .field("settle_time", &ExecutionOptions::settle_time, "goal held after the trajectory ends, s")
      .field("goal_position_tolerance", &ExecutionOptions::goal_position_tolerance, "rad, per joint")
      .field("goal_velocity_tolerance", &ExecutionOptions::goal_velocity_tolerance, "rad/s, per joint")
      .field("bandwidth", &ExecutionOptions::bandwidth, "PD bandwidth w, rad/s")
      .field("damping_ratio", &ExecutionOptions::damping_ratio, "PD damping ratio zeta")
      .field("feedback", &ExecutionOptions::feedback, "False: feed-forward only")
      .finish();
}

}  // namespace knotspan::python
