// verify() and render(): the plan executed in MuJoCo and judged, or filmed. The model is compiled per call
// (tens of ms, small next to the simulation), so calls from several threads share nothing.
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>

#include "planner/util/errors.hpp"
#include "python/src/bindings.hpp"
#include "python/src/plan_result.hpp"
#include "sim/renderer.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"

namespace py = pybind11;

namespace knotspan::python {

namespace {

// As `knotspan sim`: a model MuJoCo cannot build is bad input naming the robot.
SimModel build_model(const RobotModel& robot, const Scene& scene) {
  try {
    return SimModel::build(World(robot, scene));
  } catch (const SimError& e) {
    throw_input_error(robot.files.urdf, "", std::string("cannot build the MuJoCo model: ") + e.what());
  }
}

py::dict violation_dict(const Violation& v) {
  py::dict d;
  d["check"] = v.check;
  d["subject"] = v.subject;
  d["first_time"] = v.first_time;
  d["worst_time"] = v.worst_time;
  d["worst_value"] = v.worst_value;
  d["limit"] = v.limit;
  d["ratio"] = v.ratio;
  d["steps"] = v.steps;
  return d;
}

}  // namespace

void bind_sim(py::module_& m) {
  py::class_<VerifyReport, std::shared_ptr<VerifyReport>>(m, "Verdict")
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
      .def_readonly("limit_tolerance", &VerifyReport::limit_tolerance)
      .def_property_readonly("goal_reached", [](const VerifyReport& r) { return r.execution.goal_reached; })
      .def("__bool__", [](const VerifyReport& r) { return r.passed; })
      .def("__repr__", [](const VerifyReport& r) {
        return std::string("<knotspan.Verdict ") + (r.passed ? "passed" : "FAILED") + ", " +
               std::to_string(r.violations.size()) + " violation(s)>";
      });

  m.def(
      "verify",
      [](const RobotModel& robot, const Scene& scene, const PlanResult& plan, double limit_tolerance) {
        if (!(limit_tolerance >= 0.0) || !std::isfinite(limit_tolerance))
          throw_input_error("", "limit_tolerance", "must be a finite number >= 0");
        py::gil_scoped_release release;
        const SimModel model = build_model(robot, scene);
        VerifyOptions vo;
        vo.limit_tolerance = limit_tolerance;
        vo.csv_stride = 1 << 30;  // no per-step series: Python callers get the verdict, not verify.csv
        return std::make_shared<VerifyReport>(verify(model, plan.plan.trajectory, ExecutionOptions{}, vo));
      },
      py::arg("robot"), py::arg("scene"), py::arg("plan"), py::kw_only(),
      py::arg("limit_tolerance") = VerifyOptions{}.limit_tolerance,
      "Executes the plan in MuJoCo and returns the verdict with every violation. Releases the GIL.");

  m.def(
      "render",
      [](const RobotModel& robot, const Scene& scene, const PlanResult& plan, const std::string& path,
         int width, int height, double fps) {
        py::gil_scoped_release release;
        const SimModel model = build_model(robot, scene);
        RenderOptions ro;
        const std::filesystem::path p(path);
        ro.out_dir = p.has_parent_path() ? p.parent_path().string() : ".";
        ro.video_name = p.filename().string();
        ro.width = width;
        ro.height = height;
        ro.fps = fps;
        const RenderStats s = render(model, plan.plan.trajectory, ro);
        return s.video_path;
      },
      py::arg("robot"), py::arg("scene"), py::arg("plan"), py::arg("path") = "video.mp4", py::kw_only(),
      py::arg("width") = 640, py::arg("height") = 480, py::arg("fps") = 30.0,
      "Renders the planned motion to an MP4 (OSMesa + ffmpeg); returns its path. Releases the GIL.");
}

}  // namespace knotspan::python
