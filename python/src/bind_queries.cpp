// Queries on a robot at one configuration: forward kinematics, the TCP Jacobian, and clearances in a scene.
// Frames: a robot alone is in its base link's frame; with a scene, in the world (the robot standing on the
// scene's base pose, as every plan puts it).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "planner/robot/kinematics.hpp"
#include "planner/world/clearance.hpp"
#include "planner/world/world.hpp"
#include "python/src/bindings.hpp"
#include "python/src/numpy_convert.hpp"

namespace py = pybind11;

namespace knotspan::python {

namespace {

// The robot a query runs on: `loaded` itself, or a copy standing on the scene's base.
struct Posed {
  std::optional<World> world;
  const RobotModel* robot;
  Posed(const RobotModel& loaded, const Scene* scene) : robot(&loaded) {
    if (scene) {
      world.emplace(loaded, *scene);
      robot = &world->robot();
    }
  }
};

py::array_t<double> matrix_array(const Eigen::Matrix4d& m) {
  py::array_t<double> a({4, 4});
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.mutable_at(r, c) = m(r, c);
  return a;
}

// The TCP frame: the TCP link's axes at the TCP point.
Eigen::Isometry3d tcp_pose(const RobotModel& robot, const FrameState& fs) {
  Eigen::Isometry3d pose = link_pose(robot, fs, robot.tcp_link);
  pose.translation() = tcp_position(robot, fs);
  return pose;
}

py::array_t<double> fk(const RobotModel& loaded, const InArray& q, const std::string& link, const Scene* scene) {
  const Posed posed(loaded, scene);
  const RobotModel& robot = *posed.robot;
  const JointVector qv = from_array(q, robot.dof(), "q");
  int index = robot.tcp_link;
  if (!link.empty()) {
    index = robot.link_index(link);
    if (index < 0) throw_input_error("", "link", "'" + link + "' is not a link of robot " + robot.name);
  }
  FrameState fs;
  forward_kinematics(robot, qv.data(), fs);
  return matrix_array((link.empty() ? tcp_pose(robot, fs) : link_pose(robot, fs, index)).matrix());
}

py::array_t<double> jacobian(const RobotModel& loaded, const InArray& q, const Scene* scene) {
  const Posed posed(loaded, scene);
  const RobotModel& robot = *posed.robot;
  const JointVector qv = from_array(q, robot.dof(), "q");
  FrameState fs;
  forward_kinematics(robot, qv.data(), fs);
  PointJacobian Jv;
  point_jacobian(robot, fs, robot.tcp_body, tcp_position(robot, fs), Jv);
  const int n = robot.dof();
  py::array_t<double> J({6, n});
  for (int j = 0; j < n; ++j) {
    // A serial chain: joint j turns the TCP when its body is at or before the TCP's.
    const bool moves = j <= robot.tcp_body;
    for (int r = 0; r < 3; ++r) {
      J.mutable_at(r, j) = Jv(r, j);
      J.mutable_at(3 + r, j) = moves ? fs.axis_world[j][r] : 0.0;
    }
  }
  return J;
}

py::dict clearance_dict(const RobotModel& loaded, const Scene& scene, const InArray& q) {
  const World world(loaded, scene);
  const RobotModel& robot = world.robot();
  const JointVector qv = from_array(q, robot.dof(), "q");
  const ClearanceReport r = clearance(robot, world.scene(), qv.data());
  auto obstacle_name = [&](int e) {
    const int o = r.external[e].obstacle;
    return o >= 0 ? world.scene().obstacles[o].name : std::string();
  };
  py::dict shapes;
  for (std::size_t e = 0; e < robot.external_shapes.size(); ++e)
    shapes[py::str(robot.shapes[robot.external_shapes[e]].name)] =
        py::make_tuple(r.external[e].distance, obstacle_name(static_cast<int>(e)));
  const int nearest = r.min_external_index;
  py::dict d;
  d["min_external_m"] = nearest >= 0 ? py::cast(r.min_external) : py::none();
  d["nearest_shape"] = nearest >= 0 ? robot.shapes[robot.external_shapes[nearest]].name : std::string();
  d["nearest_obstacle"] = nearest >= 0 ? obstacle_name(nearest) : std::string();
  d["shapes"] = shapes;
  const bool any_self = r.self.pair >= 0;
  d["self_m"] = any_self ? py::cast(r.self.distance) : py::none();
  d["self_pair"] = any_self ? py::make_tuple(robot.shapes[robot.self_pairs[r.self.pair].first].name,
                                             robot.shapes[robot.self_pairs[r.self.pair].second].name)
                            : py::make_tuple();
  return d;
}

}  // namespace

void bind_queries(py::module_& m) {
  auto robot = py::reinterpret_borrow<py::object>(m.attr("Robot"));
  py::class_<RobotModel, std::shared_ptr<RobotModel>> cls = robot;
  cls.def(
         "fk",
         [](const RobotModel& r, const InArray& q, const std::string& link, const Scene* scene) {
           return fk(r, q, link, scene);
         },
         py::arg("q"), py::arg("link") = "", py::arg("scene") = nullptr,
         "The 4x4 pose of the TCP (its link's axes at the TCP point), or of `link`, at q: in the base link's "
         "frame, or in the world when a scene is given (the robot on its base pose).")
      .def(
          "jacobian",
          [](const RobotModel& r, const InArray& q, const Scene* scene) { return jacobian(r, q, scene); },
          py::arg("q"), py::arg("scene") = nullptr,
          "The 6 x dof geometric Jacobian of the TCP at q: rows 0-2 its linear velocity, 3-5 its angular velocity "
          "per unit joint rate, in the frame fk() uses.");
  m.def("clearance", &clearance_dict, py::arg("robot"), py::arg("scene"), py::arg("q"),
        "Distances at q (metres, negative: penetration): min_external_m and its nearest_shape and "
        "nearest_obstacle (None and '' for a robot without external shapes), shapes {shape: (distance, "
        "obstacle)}, and self_m with self_pair, the closest pair the SRDF does not exempt (None and ()).");
}

}  // namespace knotspan::python
