// verify() and render(): the plan executed in MuJoCo and judged, or filmed. The model is compiled per call
// (tens of ms, small next to the simulation), so calls from several threads share nothing.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "planner/io/output_folder.hpp"
#include "planner/robot/payload.hpp"
#include "planner/util/errors.hpp"
#include "python/src/bindings.hpp"
#include "python/src/plan_result.hpp"
#include "sim/plant_study.hpp"
#include "sim/renderer.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"

namespace py = pybind11;

namespace knotspan::python {

namespace {

// As `knotspan sim`: a model MuJoCo cannot build is bad input naming the robot.
SimModel build_model(const RobotModel& robot, const Scene& scene, const SimOptions& options = {}) {
  try {
    return SimModel::build(World(robot, scene), options);
  } catch (const SimError& e) {
    throw_input_error(robot.files.urdf, "", std::string("cannot build the MuJoCo model: ") + e.what());
  }
}

py::array_t<double> column(const std::vector<VerifySample>& series, double VerifySample::*member) {
  py::array_t<double> a(static_cast<py::ssize_t>(series.size()));
  double* p = a.mutable_data();
  for (const VerifySample& s : series) *p++ = s.*member;
  return a;
}

py::array_t<double> matrix(const std::vector<VerifySample>& series, JointVector VerifySample::*member,
                           py::ssize_t dof) {
  py::array_t<double> a({static_cast<py::ssize_t>(series.size()), dof});
  double* p = a.mutable_data();
  for (const VerifySample& s : series)
    for (py::ssize_t j = 0; j < dof; ++j) *p++ = (s.*member)[j];
  return a;
}

// verify.csv's columns as numpy arrays: (n,) per scalar, (n, dof) per joint quantity.
py::object series_dict(const VerifyReport& r) {
  if (r.series.empty()) return py::none();
  const py::ssize_t dof = r.series.front().q.size();
  py::dict d;
  d["t"] = column(r.series, &VerifySample::t);
  d["q"] = matrix(r.series, &VerifySample::q, dof);
  d["qd"] = matrix(r.series, &VerifySample::qd, dof);
  d["qdd"] = matrix(r.series, &VerifySample::qdd, dof);
  d["q_des"] = matrix(r.series, &VerifySample::q_des, dof);
  d["tau_cmd"] = matrix(r.series, &VerifySample::tau_cmd, dof);
  d["tau_applied"] = matrix(r.series, &VerifySample::tau_applied, dof);
  d["tau_ff"] = matrix(r.series, &VerifySample::tau_ff, dof);
  d["tcp_speed"] = column(r.series, &VerifySample::tcp_speed);
  d["joint_tracking_error"] = column(r.series, &VerifySample::joint_tracking_error);
  d["tcp_tracking_error"] = column(r.series, &VerifySample::tcp_tracking_error);
  d["min_contact_distance"] = column(r.series, &VerifySample::min_contact_distance);
  return std::move(d);
}

py::dict joint_dict(const JointSummary& j) {
  py::dict d;
  d["joint"] = j.joint;
  d["effort_limit"] = j.effort_limit;
  d["velocity_limit"] = j.velocity_limit;
  d["acceleration_limit"] = j.acceleration_limit;
  d["jerk_limit"] = j.jerk_limit > 0.0 ? py::object(py::float_(j.jerk_limit)) : py::object(py::none());
  d["lower"] = j.lower;
  d["upper"] = j.upper;
  d["max_torque_cmd"] = j.max_torque_cmd;
  d["max_torque_applied"] = j.max_torque_applied;
  d["max_velocity"] = j.max_velocity;
  d["max_acceleration"] = j.max_acceleration;
  d["max_command_velocity"] = j.max_command_velocity;
  d["max_command_acceleration"] = j.max_command_acceleration;
  d["max_command_jerk"] = j.max_command_jerk;
  d["max_jerk"] = j.max_jerk;
  d["max_torque_rate"] = j.max_torque_rate;
  d["min_position"] = j.min_position;
  d["max_position"] = j.max_position;
  d["max_tracking_error"] = j.max_tracking_error;
  d["max_torque_model_error"] = j.max_torque_model_error;
  d["saturated_steps"] = j.saturated_steps;
  return d;
}

py::dict violation_dict(const Violation& v) {
  py::dict d;
  d["check"] = v.check;
  d["subject"] = v.subject;
  d["first_time"] = v.first_time;
  d["last_time"] = v.last_time;
  d["worst_time"] = v.worst_time;
  d["worst_value"] = v.worst_value;
  d["limit"] = v.limit;
  d["ratio"] = v.ratio;
  d["steps"] = v.steps;
  return d;
}

// As the CLI's verify (apps/recorded_model.cpp): a verdict is for the payload the plan was planned for; another
// robot payload is refused unless forced.
void check_recorded_payload(const RobotModel& robot, const PlanResult& plan, bool force_model) {
  if (force_model || plan.record.payload == robot.payload) return;
  throw_input_error("", "robot",
                    "carries payload " + payload_text(robot.payload) + ", the plan was planned for " +
                        payload_text(plan.record.payload) + " (force_model=True runs it anyway)");
}

}  // namespace

void bind_sim(py::module_& m) {
  py::class_<VerifyReport, std::shared_ptr<VerifyReport>>(
      m, "Verdict", "MuJoCo's verdict on a trajectory: passed, every violation with its time, the maxima.")
      .def_readonly("passed", &VerifyReport::passed)
      .def_property_readonly("violations",
                             [](const VerifyReport& r) {
                               py::list out;
                               for (const Violation& v : r.violations) out.append(violation_dict(v));
                               return out;
                             })
      .def_readonly("max_tcp_speed", &VerifyReport::max_tcp_speed)
      .def_readonly("tcp_speed_limit", &VerifyReport::tcp_speed_limit)
      .def_readonly("max_tcp_tracking_error", &VerifyReport::max_tcp_tracking_error)
      .def_readonly("max_joint_tracking_error", &VerifyReport::max_joint_tracking_error)
      .def_readonly("max_torque_model_error", &VerifyReport::max_torque_model_error)
      .def_readonly("min_contact_distance", &VerifyReport::min_contact_distance)
      .def_readonly("max_penetration", &VerifyReport::max_penetration)
      .def_property_readonly(
          "simulator_approximations",
          [](const VerifyReport& r) {
            py::list out;
            for (const ApproximateContact& a : r.approximate_contacts) {
              py::dict d;
              d["subject"] = a.subject;
              d["steps"] = a.steps;
              d["first_time"] = a.first_time;
              d["last_time"] = a.last_time;
              d["worst_time"] = a.worst_time;
              d["worst_mujoco_depth"] = a.worst_mujoco_depth;
              d["exact_distance"] = a.exact_distance;
              d["min_exact_distance"] = a.min_exact_distance;
              out.append(d);
            }
            return out;
          },
          "contacts MuJoCo reported as penetrating that the exact distance refutes (not violations), per pair")
      .def_readonly("limit_tolerance", &VerifyReport::limit_tolerance)
      .def_readonly("torque_model_error_bound", &VerifyReport::torque_model_error_bound)
      .def_property_readonly("goal_reached", [](const VerifyReport& r) { return r.execution.goal_reached; })
      .def_property_readonly("joints",
                             [](const VerifyReport& r) {
                               py::list out;
                               for (const JointSummary& j : r.joints) out.append(joint_dict(j));
                               return out;
                             })
      .def_property_readonly("steps", [](const VerifyReport& r) { return r.execution.steps; })
      .def_property_readonly("physics_wall_s", [](const VerifyReport& r) { return r.execution.wall_time; })
      .def_property_readonly("series", &series_dict,
                             "verify.csv's columns (dict of numpy arrays), or None unless "
                             "VerifyOptions.keep_series")
      .def("__bool__", [](const VerifyReport& r) { return r.passed; })
      .def("__repr__", [](const VerifyReport& r) {
        return std::string("<knotspan.Verdict ") + (r.passed ? "passed" : "FAILED") + ", " +
               std::to_string(r.violations.size()) + " violation(s)>";
      });

  m.def(
      "verify",
      [](const RobotModel& robot, const Scene& scene, const PlanResult& plan,
         const std::optional<VerifyOptions>& options, const SimOptions& sim,
         const ExecutionOptions& execution, std::optional<double> limit_tolerance, bool force_model) {
        check_recorded_payload(robot, plan, force_model);
        VerifyOptions vo = options ? *options : python_verify_defaults();
        if (limit_tolerance) {
          if (!(*limit_tolerance >= 0.0) || !std::isfinite(*limit_tolerance))
            throw_input_error("", "limit_tolerance", "must be a finite number >= 0");
          vo.limit_tolerance = *limit_tolerance;
        }
        py::gil_scoped_release release;
        const SimModel model = build_model(robot, scene, sim);
        return std::make_shared<VerifyReport>(verify(model, plan.plan.trajectory, execution, vo));
      },
      py::arg("robot"), py::arg("scene"), py::arg("plan"), py::arg("options") = py::none(), py::kw_only(),
      py::arg("sim") = SimOptions{}, py::arg("execution") = ExecutionOptions{},
      py::arg("limit_tolerance") = py::none(), py::arg("force_model") = false,
      "Executes the plan in MuJoCo and returns the verdict with every violation. `limit_tolerance`, when "
      "given, overrides options.limit_tolerance. A robot whose payload is not the one the plan was planned "
      "for raises InputError unless force_model. Releases the GIL.");

  m.def(
      "verify_plant",
      [](const RobotModel& robot, const Scene& scene, const PlanResult& plan, const std::string& plant,
         const std::string& controller, int samples, std::uint64_t seed, double bandwidth_hz, double integral_hz,
         bool margins, const std::string& tracking, const py::object& max_tcp_tracking_error, int threads,
         bool force_model) {
        // As `verify --plant`: the set and every option before any work.
        check_recorded_payload(robot, plan, force_model);
        PlantStudyOptions o;
        o.set = plant_set_argument(plant, "plant");
        o.execution.controller = parse_controller(controller, "controller");
        o.samples = samples;
        o.seed = seed;
        o.threads = threads;
        o.margins = margins;
        o.execution.bandwidth = 2.0 * M_PI * bandwidth_hz;
        o.execution.integral_hz = integral_hz;
        o.verify = python_verify_defaults();
        o.tracking = parse_tracking_rule(tracking, "tracking");
        if (!max_tcp_tracking_error.is_none()) {
          // Refused, not ignored: only the tcp rule judges a fixed TCP bound.
          if (o.tracking != TrackingRule::kTcpBound)
            throw_input_error("", "max_tcp_tracking_error", "is judged only with tracking='tcp' (the default rule is 'clearance')");
          const double bound = max_tcp_tracking_error.cast<double>();
          if (!(bound > 0.0) || !std::isfinite(bound))
            throw_input_error("", "max_tcp_tracking_error", "must be a positive number of metres");
          o.verify.max_tcp_tracking_error = bound;
        }
        check_plant_study_options(o, false);
        std::string text;
        {
          py::gil_scoped_release release;
          const SimModel model = build_model(robot, scene);
          text = plant_study_json_text(run_plant_study(model, plan.plan.trajectory, o), o);
        }
        return py::module_::import("json").attr("loads")(text);
      },
      py::arg("robot"), py::arg("scene"), py::arg("plan"), py::arg("plant"), py::kw_only(),
      py::arg("controller") = "torque", py::arg("samples") = 100, py::arg("seed") = 1,
      py::arg("bandwidth_hz") = 10.0, py::arg("integral_hz") = 0.0, py::arg("margins") = true,
      py::arg("tracking") = "clearance", py::arg("max_tcp_tracking_error") = py::none(), py::arg("threads") = 0,
      py::arg("force_model") = false,
      "Runs the plan on plants that differ from the model, as `knotspan verify --plant`: `plant` is a set "
      "('payload=0..5,com=0.1,inertia=0.1,delay=2') or a plant-set YAML file, `controller` 'torque', "
      "'position' or 'franka', `tracking` 'clearance' (every shape's deviation below the clearance the plan "
      "keeps there) or 'tcp' (the TCP's below `max_tcp_tracking_error`, default 1 mm). Returns plant.json's content as a dict: pass rate, every run, the worst, the "
      "margins. Deterministic for a seed; `threads` 0 uses every core. Releases the GIL.");

  m.def(
      "render",
      [](const RobotModel& robot, const Scene& scene, const PlanResult& plan, const std::string& path,
         int width, int height, double fps) {
        // As the CLI does: every argument and the path before any work.
        check_output_file(path, "path");
        RenderOptions ro;
        const std::filesystem::path p(path);
        ro.out_dir = p.has_parent_path() ? p.parent_path().string() : ".";
        ro.video_name = p.filename().string();
        ro.width = width;
        ro.height = height;
        ro.fps = fps;
        const SimOptions sim;
        check_render_options(ro, sim.offscreen_width, sim.offscreen_height);
        py::gil_scoped_release release;
        const SimModel model = build_model(robot, scene, sim);
        const RenderStats s = render(model, plan.plan.trajectory, ro);
        return s.video_path;
      },
      py::arg("robot"), py::arg("scene"), py::arg("plan"), py::arg("path") = "video.mp4", py::kw_only(),
      py::arg("width") = 640, py::arg("height") = 480, py::arg("fps") = 30.0,
      "Renders the planned motion to an MP4 (OSMesa + ffmpeg); returns its path. A path that cannot take the "
      "file or a bad size or rate raises InputError before any work; a failed write (disk full) raises "
      "OutputError and leaves the older file, if any. Releases the GIL.");
}

}  // namespace knotspan::python
