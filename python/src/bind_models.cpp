// Robot and Scene: loaded once, immutable, shared (shared_ptr holders) by every plan that uses them.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"
#include "planner/request/task_set.hpp"
#include "python/src/bindings.hpp"
#include "python/src/numpy_convert.hpp"

namespace py = pybind11;

namespace knotspan::python {

namespace {

py::dict state_dict(const BoundaryState& s) {
  py::dict d;
  d["q"] = to_array(s.q);
  d["qd"] = to_array(s.qd);
  d["qdd"] = to_array(s.qdd);
  return d;
}

}  // namespace

void bind_models(py::module_& m) {
  py::class_<RobotModel, std::shared_ptr<RobotModel>>(
      m, "Robot", "A robot: its URDF, side file, SRDF, tool and payload, with its joint limits.")
      .def(py::init([](const std::string& urdf, const std::string& side, const std::string& srdf,
                       const std::string& tool, const std::vector<double>& payload) {
             // Checked before any file is read, as the CLI checks --payload.
             const Payload p = payload.empty() ? Payload{} : payload_from_values(payload, "", "payload");
             py::gil_scoped_release release;
             return std::make_shared<RobotModel>(RobotModel::load(RobotFiles{urdf, side, srdf, tool}, p));
           }),
           py::arg("urdf"), py::arg("side") = "", py::arg("srdf") = "", py::arg("tool") = "",
           py::arg("payload") = std::vector<double>{})
      .def_readonly("name", &RobotModel::name)
      .def_property_readonly("dof", &RobotModel::dof)
      .def_property_readonly("joint_names", &RobotModel::joint_names)
      .def_property_readonly("urdf", [](const RobotModel& r) { return r.files.urdf; })
      .def_property_readonly("side", [](const RobotModel& r) { return r.files.side; })
      .def_property_readonly("srdf", [](const RobotModel& r) { return r.files.srdf; })
      .def_property_readonly("tool", [](const RobotModel& r) { return r.files.tool; })
      .def_property_readonly(
          "payload",
          [](const RobotModel& r) { return r.payload.declared() ? payload_values(r.payload) : std::vector<double>{}; })
      .def_property_readonly("lower", [](const RobotModel& r) { return to_array(r.lower()); })
      .def_property_readonly("upper", [](const RobotModel& r) { return to_array(r.upper()); })
      .def_property_readonly("velocity_limit",
                             [](const RobotModel& r) { return to_array(r.velocity_limit()); })
      .def_property_readonly("acceleration_limit",
                             [](const RobotModel& r) { return to_array(r.acceleration_limit()); })
      .def_property_readonly("effort_limit", [](const RobotModel& r) { return to_array(r.effort_limit()); })
      // None for a robot whose side file gives no jerk limits (nothing planned or checked).
      .def_property_readonly("jerk_limit",
                             [](const RobotModel& r) -> py::object {
                               if (!r.has_jerk_limits()) return py::none();
                               return std::move(to_array(r.jerk_limit()));
                             })
      .def("__repr__", [](const RobotModel& r) {
        return "<knotspan.Robot " + r.name + ", " + std::to_string(r.dof()) + " joints>";
      });

  py::class_<Scene, std::shared_ptr<Scene>>(
      m, "Scene", "A scene: its obstacles, the robot's base pose and the robot files, tool and payload it names.")
      .def(py::init([](const std::string& path) {
             py::gil_scoped_release release;
             return std::make_shared<Scene>(Scene::load(path));
           }),
           py::arg("path"))
      .def_readonly("name", &Scene::name)
      .def_readonly("file", &Scene::file)
      .def_property_readonly(
          "robot_files",
          [](const Scene& s) { return py::make_tuple(s.robot_urdf, s.robot_side, s.robot_srdf); })
      .def_readonly("robot_tool", &Scene::robot_tool,
                    "the tool the scene's robot block names (robot.tool), resolved; empty: none")
      .def_property_readonly(
          "robot_payload",
          [](const Scene& s) {
            return s.robot_payload.declared() ? payload_values(s.robot_payload) : std::vector<double>{};
          },
          "the payload the scene's robot block declares (robot.payload) as [mass, cx, cy, cz, ixx, iyy, izz, "
          "ixy, ixz, iyz]; empty: none")
      .def_property_readonly("obstacles",
                             [](const Scene& s) {
                               std::vector<std::string> names;
                               for (const Obstacle& o : s.obstacles) names.push_back(o.name);
                               return names;
                             })
      .def("__repr__", [](const Scene& s) {
        return "<knotspan.Scene " + s.name + ", " + std::to_string(s.obstacles.size()) + " obstacles>";
      });

  m.def(
      "load_tasks",
      [](const std::string& path, const RobotModel& robot) {
        const TaskSet set = TaskSet::load(path, robot);
        py::list out;
        for (const Task& t : set.tasks) {
          py::dict d;
          d["name"] = t.name;
          d["start_name"] = t.start_name;
          d["goal_name"] = t.goal_name;
          d["start"] = state_dict(t.start);
          d["goal"] = state_dict(t.goal);
          out.append(d);
        }
        return out;
      },
      py::arg("path"), py::arg("robot"), "The tasks of a task file, values in the robot's joint order.");
}

}  // namespace knotspan::python
