// Tool::load: a tool file (YAML) -> Tool. Every number is checked here; attaching happens in
// RobotModel::load.
#include <algorithm>
#include <cmath>
#include <set>

#include "planner/formats/file_formats.hpp"
#include "planner/robot/rigid_inertia.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/robot/tool.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/yaml_reader.hpp"

namespace knotspan {

namespace {

void read_shapes(const YamlField& root, Tool& tool) {
  std::set<std::string> names;
  auto name = [&](const YamlField& f, ToolShape& s) {
    s.name = f["name"].as_string();
    if (s.name.empty()) f["name"].fail("must not be empty");
    if (!names.insert(s.name).second) f["name"].fail("duplicate shape name '" + s.name + "'");
  };
  // A box: centre, optional rpy (URDF's convention) and half extents along its own axes, in the tool frame.
  auto add_box = [&](const YamlField& f) {
    ToolShape s;
    name(f, s);
    s.kind = RobotShapeKind::kBox;
    s.box_center = f["center"].as_vec3();
    if (f.has("rpy")) s.box_rotation = rotation_from_rpy(f["rpy"].as_vec3());
    s.half_extents = f["half_extents"].as_vec3();
    if (!(s.half_extents.minCoeff() > 0.0)) f["half_extents"].fail("every half extent must be positive");
    s.p1 = s.p2 = s.box_center;
    tool.shapes.push_back(s);
  };
  auto add = [&](const YamlField& f, bool sphere) {
    ToolShape s;
    name(f, s);
    if (sphere) {
      s.p1 = s.p2 = f["center"].as_vec3();
    } else {
      s.p1 = f["p1"].as_vec3();
      s.p2 = f["p2"].as_vec3();
    }
    s.radius = f["radius"].as_number();
    if (!(s.radius > 0.0)) f["radius"].fail("must be positive");
    s.is_sphere = sphere;
    tool.shapes.push_back(s);
  };
  for (const auto& [key, sphere] : {std::pair<const char*, bool>{"capsules", false}, {"spheres", true}})
    if (root.has(key)) {
      const YamlField list = root[key];
      for (std::size_t i = 0; i < list.size(); ++i) add(list.at(i), sphere);
    }
  if (root.has("boxes")) {
    const YamlField list = root["boxes"];
    for (std::size_t i = 0; i < list.size(); ++i) add_box(list.at(i));
  }
  if (tool.shapes.empty()) root.fail("no collision shapes (capsules, spheres or boxes)");
}

}  // namespace

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Tool Tool::load(const std::string& file) {
  const YamlField root = YamlField::load_file(file, formats::tool());
  Tool tool;
  tool.file = file;
  tool.name = root["name"].as_string();
  if (tool.name.empty()) root["name"].fail("must not be empty");
  if (root.has("link")) {
    tool.mount_link = root["link"].as_string();
    if (tool.mount_link.empty())
      root["link"].fail("must not be empty (leave it out to mount on the TCP link)");
  }
  if (root.has("pose")) {
    const YamlField pose = root["pose"];
    if (pose.has("xyz")) tool.pose.translation() = pose["xyz"].as_vec3();
    if (pose.has("rpy")) tool.pose.linear() = rotation_from_rpy(pose["rpy"].as_vec3());
  }
  tool.tcp = root["tcp"].as_vec3();
  if (root.has("mass")) {
    tool.mass = root["mass"].as_number();
    const std::string problem = mass_problem(tool.mass);
    if (!problem.empty()) root["mass"].fail(problem);
  }
  if (tool.mass > 0.0) {
    // A payload with a mass but no centre of mass would put it at the tool frame's origin: say where it is.
    tool.com = root["center_of_mass"].as_vec3();
    if (root.has("inertia")) tool.inertia_com = read_rigid_inertia(root["inertia"]);
  } else {
    for (const char* k : {"center_of_mass", "inertia"})
      if (root.has(k)) root[k].fail("given for a tool without mass (add 'mass: <kg>')");
  }
  read_shapes(root, tool);
  return tool;
}

}  // namespace knotspan
