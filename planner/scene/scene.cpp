#include "planner/scene/scene.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include "planner/formats/file_formats.hpp"
#include "planner/scene/mesh_loader.hpp"
#include "planner/scene/moveit_scene.hpp"
#include "planner/scene/occupancy_loader.hpp"
#include "planner/scene/scene_bounds.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/yaml_reader.hpp"

namespace knotspan {

const char* kind_name(ObstacleKind k) {
  switch (k) {
    case ObstacleKind::kBox:
      return "box";
    case ObstacleKind::kSphere:
      return "sphere";
    case ObstacleKind::kCapsule:
      return "capsule";
    case ObstacleKind::kCylinder:
      return "cylinder";
    case ObstacleKind::kMesh:
      return "mesh";
    case ObstacleKind::kOccupancy:
      return "occupancy";
  }
  return "?";
}

void update_bound(Obstacle& o) {
  switch (o.kind) {
    case ObstacleKind::kBox:
      o.bound_center = o.box.center;
      o.bound_radius = o.box.half_extents.norm();
      break;
    case ObstacleKind::kSphere:
      o.bound_center = o.sphere.center;
      o.bound_radius = o.sphere.radius;
      break;
    case ObstacleKind::kCapsule:
      o.bound_center = 0.5 * (o.capsule.a + o.capsule.b);
      o.bound_radius = 0.5 * (o.capsule.b - o.capsule.a).norm() + o.capsule.radius;
      break;
    case ObstacleKind::kCylinder:
      o.bound_center = o.cylinder.center;
      o.bound_radius = std::hypot(o.cylinder.radius, o.cylinder.half_length);
      break;
    case ObstacleKind::kMesh:
      o.bound_center = o.mesh.bounds.center;
      o.bound_radius = o.mesh.bounds.half_extents.norm();
      break;
    case ObstacleKind::kOccupancy:
      o.bound_center = o.voxels.bounds.center;
      o.bound_radius = o.voxels.bounds.half_extents.norm();
      break;
  }
}

int Scene::obstacle_index(const std::string& n) const {
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (obstacles[i].name == n) return static_cast<int>(i);
  return -1;
}

namespace {
double non_negative(const YamlField& f) {
  double v = f.as_number();
  if (v < 0.0) f.fail("must not be negative (got " + number_text(v) + ")");
  return v;
}

std::string resolve_path(const YamlField& f, const std::string& scene_file) {
  std::filesystem::path p(f.as_string());
  if (p.empty()) f.fail("must not be empty");
  return p.is_absolute() ? p.string()
                         : (std::filesystem::path(scene_file).parent_path() / p).lexically_normal().string();
}
}  // namespace

Scene Scene::load(const std::string& file) {
  if (is_moveit_planning_scene(file)) return load_moveit_planning_scene(file);
  YamlField root = YamlField::load_file(file, formats::scene());
  Scene scene;
  scene.file = file;
  scene.name = root.has("name") ? root["name"].as_string() : std::filesystem::path(file).stem().string();
  if (root.has("robot")) {
    YamlField robot = root["robot"];
    auto resolve = [&](const char* key) -> std::string {
      if (!robot.has(key)) return "";
      std::filesystem::path p(robot[key].as_string());
      if (p.empty()) robot[key].fail("must not be empty");
      return p.is_absolute() ? p.string()
                             : (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
    };
    scene.robot_urdf = resolve("urdf");
    scene.robot_side = resolve("side");
    scene.robot_srdf = resolve("srdf");
    scene.robot_tool = resolve("tool");
    if (robot.has("payload")) scene.robot_payload = read_payload(robot["payload"]);
    if (scene.robot_urdf.empty() && !(scene.robot_side.empty() && scene.robot_srdf.empty()))
      robot[scene.robot_side.empty() ? "srdf" : "side"].fail("needs robot.urdf beside it");
    if (robot.has("base")) {
      YamlField base = robot["base"];
      scene.base_pose.translation() = base["position"].as_vec3();
      if (base.has("rotation")) scene.base_pose.linear() = base["rotation"].as_rotation();
    }
  }
  YamlField list = root["obstacles"];
  if (list.size() > static_cast<std::size_t>(kMaxObstacles))
    list.fail(std::to_string(list.size()) + " obstacles, above the largest supported " +
              std::to_string(kMaxObstacles) + " (kMaxObstacles)");
  std::set<std::string> names;
  std::size_t triangles = 0, voxels = 0;  // over every mesh, every occupancy map of the scene
  for (std::size_t i = 0; i < list.size(); ++i) {
    YamlField f = list.at(i);
    Obstacle o;
    o.name = f["name"].as_string();
    if (!names.insert(o.name).second) f["name"].fail("duplicate obstacle name '" + o.name + "'");
    std::string type = f["type"].as_string();
    if (type == "box") {
      o.kind = ObstacleKind::kBox;
      o.box.center = f["center"].as_vec3();
      o.box.half_extents = f["half_extents"].as_vec3();
      for (int k = 0; k < 3; ++k)
        if (o.box.half_extents[k] < 0.0) f["half_extents"].fail("must not be negative");
      o.box.rotation = f.has("rotation") ? f["rotation"].as_rotation() : Eigen::Matrix3d::Identity();
    } else if (type == "sphere") {
      o.kind = ObstacleKind::kSphere;
      o.sphere.center = f["center"].as_vec3();
      o.sphere.radius = non_negative(f["radius"]);
    } else if (type == "capsule") {
      o.kind = ObstacleKind::kCapsule;
      o.capsule.a = f["p1"].as_vec3();
      o.capsule.b = f["p2"].as_vec3();
      o.capsule.radius = non_negative(f["radius"]);
    } else if (type == "cylinder") {
      o.kind = ObstacleKind::kCylinder;
      o.cylinder.center = f["center"].as_vec3();
      o.cylinder.radius = non_negative(f["radius"]);
      o.cylinder.half_length = 0.5 * non_negative(f["length"]);
      // The axis directly, or a rotation whose third column it is (MuJoCo's and URDF's convention).
      if (f.has("axis") == f.has("rotation")) f.fail("a cylinder needs exactly one of 'axis' and 'rotation'");
      if (f.has("axis")) {
        const Eigen::Vector3d axis = f["axis"].as_vec3();
        if (!(axis.norm() > 1e-9)) f["axis"].fail("must not be zero");
        o.cylinder.axis = axis.normalized();
      } else {
        o.cylinder.axis = f["rotation"].as_rotation().col(2);
      }
    } else if (type == "mesh") {
      o.kind = ObstacleKind::kMesh;
      o.mesh_file = resolve_path(f["file"], file);
      // scale: one number for all axes or one per axis (of the file's frame, before the rotation).
      Eigen::Vector3d scale = Eigen::Vector3d::Ones();
      if (f.has("scale")) {
        const YamlField s = f["scale"];
        scale = s.is_sequence() ? s.as_vec3() : Eigen::Vector3d::Constant(s.as_number());
        if (!(scale.cwiseAbs().minCoeff() > 0.0)) s.fail("must not be zero");
      }
      const Eigen::Vector3d center = f.has("center") ? f["center"].as_vec3() : Eigen::Vector3d::Zero();
      const Eigen::Matrix3d rotation =
          f.has("rotation") ? f["rotation"].as_rotation() : Eigen::Matrix3d::Identity();
      o.mesh = load_mesh(o.mesh_file, scale, rotation, center, f["file"].file(), f["file"].path());
      triangles += o.mesh.triangles.size();
      if (triangles > kMaxMeshTriangles)
        f["file"].fail("brings the scene's mesh triangles to " + std::to_string(triangles) +
                       ", above the largest supported " + std::to_string(kMaxMeshTriangles) +
                       " (kMaxMeshTriangles, over all its meshes)");
    } else if (type == "occupancy") {
      // One obstacle for the whole map rather than one box obstacle per voxel: the scene-level broad phase
      // then tests one bounding box, and the map's own hierarchy prunes the voxels (thousands of box
      // obstacles would each cost a bound per sample). The map frame is posed like robot.base.
      o.kind = ObstacleKind::kOccupancy;
      o.occupancy_file = resolve_path(f["file"], file);
      std::optional<double> voxel_size;
      if (f.has("voxel_size")) voxel_size = f["voxel_size"].as_number();
      const Eigen::Vector3d position = f.has("position") ? f["position"].as_vec3() : Eigen::Vector3d::Zero();
      const Eigen::Matrix3d rotation =
          f.has("rotation") ? f["rotation"].as_rotation() : Eigen::Matrix3d::Identity();
      o.voxels = load_occupancy(o.occupancy_file, voxel_size, rotation, position, f["file"].file(),
                                f["file"].path(), f.path() + ".voxel_size");
      voxels += o.voxels.voxel_count;
      if (voxels > kMaxVoxels)
        f["file"].fail("brings the scene's occupied voxels to " + std::to_string(voxels) +
                       ", above the largest supported " + std::to_string(kMaxVoxels) +
                       " (kMaxVoxels, over all its maps)");
    } else {
      f["type"].fail("unknown obstacle type '" + type +
                     "' (box, sphere, capsule, cylinder, mesh or occupancy)");
    }
    update_bound(o);
    scene.obstacles.push_back(o);
  }
  return scene;
}

}  // namespace knotspan
