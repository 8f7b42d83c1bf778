// Robot and Scene: loaded once, immutable, shared (shared_ptr holders) by every plan that uses them.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"
#include "planner/request/task_set.hpp"
#include "python/src/bindings.hpp"
#include "python/src/model_pickle.hpp"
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

std::vector<double> xyz(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// One obstacle as plain data, world frame, metres: the kind's own numbers, the file it was read from, and the
// bounding sphere the broad phase uses.
py::dict obstacle_dict(const Obstacle& o) {
  py::dict d;
  d["name"] = o.name;
  d["kind"] = kind_name(o.kind);
  switch (o.kind) {
    case ObstacleKind::kBox: {
      std::vector<std::vector<double>> rows;
      for (int i = 0; i < 3; ++i) rows.push_back(xyz(o.box.rotation.row(i).transpose()));
      d["center"] = xyz(o.box.center);
      d["half_extents"] = xyz(o.box.half_extents);
      d["rotation"] = rows;
      break;
    }
    case ObstacleKind::kSphere:
      d["center"] = xyz(o.sphere.center);
      d["radius"] = o.sphere.radius;
      break;
    case ObstacleKind::kCapsule:
      d["p1"] = xyz(o.capsule.a);
      d["p2"] = xyz(o.capsule.b);
      d["radius"] = o.capsule.radius;
      break;
    case ObstacleKind::kCylinder:
      d["center"] = xyz(o.cylinder.center);
      d["axis"] = xyz(o.cylinder.axis);
      d["radius"] = o.cylinder.radius;
      d["half_length"] = o.cylinder.half_length;
      break;
    case ObstacleKind::kMesh:
      d["file"] = o.mesh_file;
      d["vertices"] = o.mesh.vertices.size();
      d["triangles"] = o.mesh.triangles.size();
      break;
    case ObstacleKind::kOccupancy:
      d["file"] = o.occupancy_file;
      break;
  }
  d["bound_center"] = xyz(o.bound_center);
  d["bound_radius"] = o.bound_radius;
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
      // By content (model_pickle.hpp): the same model in a process or on a machine without its files.
      .def(py::pickle([](const RobotModel& r) { return robot_state(r); },
                      [](const py::dict& state) { return robot_from_state(state); }))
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
      .def_static("from_yaml", &scene_from_yaml, py::arg("text"), py::arg("base_dir") = "",
                  "A scene from the text of a scene file (not a path). Relative file names in it (meshes, clouds, "
                  "robot files) resolve against base_dir (default: the working directory).")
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
      .def_property_readonly(
          "obstacle_shapes",
          [](const Scene& s) {
            py::list out;
            for (const Obstacle& o : s.obstacles) out.append(obstacle_dict(o));
            return out;
          },
          "each obstacle as a dict (world frame, metres): name, kind ('box', 'sphere', 'capsule', 'cylinder', "
          "'mesh', 'occupancy'), the kind's numbers (box: center, half_extents, rotation rows; sphere: center, "
          "radius; capsule: p1, p2, radius; cylinder: center, axis, radius, half_length; mesh: file, vertices, "
          "triangles; occupancy: file), and bound_center, bound_radius")
      .def(py::pickle([](const Scene& s) { return scene_state(s); },
                      [](const py::dict& state) { return scene_from_state(state); }))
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
