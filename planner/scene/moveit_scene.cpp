#include "planner/scene/moveit_scene.hpp"

#include <filesystem>
#include <map>
#include <set>

#include "planner/formats/file_formats.hpp"
#include "planner/scene/scene_bounds.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/yaml_reader.hpp"

namespace knotspan {

namespace {

Eigen::Vector3d read_xyz(const YamlField& f) {
  return Eigen::Vector3d(f["x"].as_number(), f["y"].as_number(), f["z"].as_number());
}

Eigen::Quaterniond read_quaternion(const YamlField& f) {
  Eigen::Quaterniond q(f["w"].as_number(), f["x"].as_number(), f["y"].as_number(), f["z"].as_number());
  if (!(q.norm() > 1e-9)) f.fail("a zero quaternion is no rotation");
  return q.normalized();
}

Eigen::Isometry3d read_pose(const YamlField& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = read_quaternion(f["orientation"]).toRotationMatrix();
  t.translation() = read_xyz(f["position"]);
  return t;
}

Eigen::Isometry3d read_transform(const YamlField& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = read_quaternion(f["rotation"]).toRotationMatrix();
  t.translation() = read_xyz(f["translation"]);
  return t;
}

std::string frame_of(const YamlField& f) {
  return f.has("header") && f["header"].has("frame_id") ? f["header"]["frame_id"].as_string() : "";
}

void refuse_unless_empty(const YamlField& parent, const char* key, const std::string& why) {
  if (parent.has(key) && parent[key].size() > 0) parent[key].fail(why);
}

// The k-th pose of `poses` (one per shape), or the identity when the message gives none for that list.
Eigen::Isometry3d shape_pose(const YamlField& object, const char* poses, std::size_t k, std::size_t count,
                             const char* shapes) {
  if (!object.has(poses)) {
    if (count > 0) object.fail(std::string("has ") + shapes + " but no " + poses);
    return Eigen::Isometry3d::Identity();
  }
  const YamlField p = object[poses];
  if (p.size() != count)
    p.fail(std::to_string(p.size()) + " poses for " + std::to_string(count) + " " + shapes + " (one each)");
  return read_pose(p.at(k));
}

double positive(const YamlField& f, double v, const std::string& what) {
  if (!(v > 0.0)) f.fail(what + " must be positive (got " + number_text(v) + ")");
  return v;
}

Obstacle primitive_obstacle(const YamlField& p, const Eigen::Isometry3d& pose) {
  Obstacle o;
  const int type = p["type"].as_int();
  const std::vector<double> d = p["dimensions"].as_numbers();
  auto need = [&](std::size_t n, const char* what) {
    if (d.size() != n) p["dimensions"].fail(std::string("a ") + what + " takes " + std::to_string(n) + " dimensions, got " + std::to_string(d.size()));
  };
  switch (type) {
    case 1:  // BOX: full sizes along the pose's axes
      need(3, "box");
      o.kind = ObstacleKind::kBox;
      o.box.center = pose.translation();
      o.box.rotation = pose.linear();
      for (int k = 0; k < 3; ++k) o.box.half_extents[k] = 0.5 * positive(p["dimensions"], d[k], "a box's size");
      break;
    case 2:  // SPHERE
      need(1, "sphere");
      o.kind = ObstacleKind::kSphere;
      o.sphere.center = pose.translation();
      o.sphere.radius = positive(p["dimensions"], d[0], "a sphere's radius");
      break;
    case 3:  // CYLINDER: [height, radius], its axis the pose's z
      need(2, "cylinder");
      o.kind = ObstacleKind::kCylinder;
      o.cylinder.center = pose.translation();
      o.cylinder.axis = pose.linear().col(2);
      o.cylinder.half_length = 0.5 * positive(p["dimensions"], d[0], "a cylinder's height");
      o.cylinder.radius = positive(p["dimensions"], d[1], "a cylinder's radius");
      break;
    case 4:
      p["type"].fail("cones (4) are not supported: box (1), sphere (2), cylinder (3) or a mesh");
    case 5:
      p["type"].fail("prisms (5) are not supported: box (1), sphere (2), cylinder (3) or a mesh");
    default:
      p["type"].fail("unknown primitive type " + std::to_string(type) + " (1 box, 2 sphere, 3 cylinder)");
  }
  return o;
}

Obstacle mesh_obstacle(const YamlField& m, const Eigen::Isometry3d& pose, std::size_t& scene_triangles) {
  const YamlField vs = m["vertices"], ts = m["triangles"];
  std::vector<Eigen::Vector3d> vertices;
  for (std::size_t i = 0; i < vs.size(); ++i) vertices.push_back(read_xyz(vs.at(i)));
  std::vector<std::array<int, 3>> triangles;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const YamlField idx = ts.at(i)["vertex_indices"];
    if (idx.size() != 3) idx.fail("a triangle has 3 vertex indices, got " + std::to_string(idx.size()));
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      t[k] = idx.at(k).as_int();
      if (t[k] < 0 || t[k] >= static_cast<int>(vertices.size()))
        idx.at(k).fail("vertex index " + std::to_string(t[k]) + " is not one of the " +
                       std::to_string(vertices.size()) + " vertices");
    }
    triangles.push_back(t);
  }
  scene_triangles += triangles.size();
  if (scene_triangles > kMaxMeshTriangles)
    ts.fail("brings the scene's mesh triangles to " + std::to_string(scene_triangles) +
            ", above the largest supported " + std::to_string(kMaxMeshTriangles) + " (kMaxMeshTriangles)");
  Obstacle o;
  o.kind = ObstacleKind::kMesh;
  const std::string wrong =
      make_mesh(vertices, triangles, Eigen::Vector3d::Ones(), pose.linear(), pose.translation(), o.mesh);
  if (!wrong.empty()) m.fail(wrong);
  return o;
}

}  // namespace

bool is_moveit_planning_scene(const std::string& file) { return yaml_mapping_has(file, "world", "obstacles"); }

Scene load_moveit_planning_scene(const std::string& file) {
  const YamlField root = YamlField::load_file(file, formats::moveit_planning_scene());
  Scene scene;
  scene.file = file;
  scene.name = root.has("name") && !root["name"].as_string().empty() ? root["name"].as_string()
                                                                     : std::filesystem::path(file).stem().string();
  if (root.has("is_diff") && root["is_diff"].as_bool())
    root["is_diff"].fail("a diff is not a whole scene: give the full planning scene");

  std::string planning_frame;
  bool frame_known = false;
  if (root.has("robot_state")) {
    const YamlField rs = root["robot_state"];
    if (rs.has("is_diff") && rs["is_diff"].as_bool()) rs["is_diff"].fail("must be false: a whole robot state");
    refuse_unless_empty(rs, "attached_collision_objects",
                        "attached objects are not read: give what the robot holds as a tool file (--tool)");
    if (rs.has("multi_dof_joint_state")) {
      const YamlField md = rs["multi_dof_joint_state"];
      const YamlField names = md["joint_names"], transforms = md["transforms"];
      if (names.size() > 1)
        names.fail(std::to_string(names.size()) + " multi-DOF joints; knotspan places the robot's root by one virtual joint");
      if (transforms.size() != names.size())
        transforms.fail(std::to_string(transforms.size()) + " transforms for " + std::to_string(names.size()) + " joints");
      if (names.size() == 1) {
        scene.base_pose = read_transform(transforms.at(0));
        planning_frame = frame_of(md);
        frame_known = true;
      }
    }
  }

  // Frames the objects may be given in: the planning frame and its fixed children.
  std::map<std::string, Eigen::Isometry3d> frames;
  std::vector<YamlField> fixed;
  if (root.has("fixed_frame_transforms"))
    for (std::size_t i = 0; i < root["fixed_frame_transforms"].size(); ++i)
      fixed.push_back(root["fixed_frame_transforms"].at(i));

  const YamlField world = root["world"];
  if (world.has("octomap") && world["octomap"].has("octomap")) {
    const YamlField om = world["octomap"]["octomap"];
    refuse_unless_empty(om, "data", "an octomap is not read from the message: save it as a .bt file and add it as "
                                    "an occupancy obstacle of a knotspan scene");
  }
  std::set<std::string> names;
  std::size_t triangles = 0;
  const std::size_t count = world.has("collision_objects") ? world["collision_objects"].size() : 0;
  for (std::size_t i = 0; i < count; ++i) {
    const YamlField object = world["collision_objects"].at(i);
    const std::string id = object["id"].as_string();
    if (id.empty()) object["id"].fail("must not be empty");
    if (object.has("operation")) {
      const std::string op = object["operation"].as_string();
      if (op != "0" && op != "b'\\x00'")
        object["operation"].fail("'" + op + "': only ADD (0) makes a scene; REMOVE, APPEND and MOVE edit one");
    }
    refuse_unless_empty(object, "planes", "planes are infinite: give a box instead");
    std::string frame = frame_of(object);
    if (!frame_known) {
      planning_frame = frame;
      frame_known = true;
    }
    if (frames.empty()) {
      frames[planning_frame] = Eigen::Isometry3d::Identity();
      for (const YamlField& t : fixed) {
        const std::string parent = frame_of(t);
        if (parent != planning_frame)
          t["header"]["frame_id"].fail("'" + parent + "' is not the planning frame '" + planning_frame + "'");
        frames[t["child_frame_id"].as_string()] = read_transform(t["transform"]);
      }
    }
    const auto in = frames.find(frame);
    if (in == frames.end())
      (object.has("header") ? object["header"] : object)
          .fail("frame '" + frame + "' is neither the planning frame '" + planning_frame +
                "' nor a child of it in fixed_frame_transforms");
    const Eigen::Isometry3d object_pose = in->second * (object.has("pose") ? read_pose(object["pose"])
                                                                           : Eigen::Isometry3d::Identity());
    std::vector<Obstacle> shapes;
    const std::size_t np = object.has("primitives") ? object["primitives"].size() : 0;
    const std::size_t nm = object.has("meshes") ? object["meshes"].size() : 0;
    for (std::size_t k = 0; k < np; ++k)
      shapes.push_back(primitive_obstacle(object["primitives"].at(k),
                                          object_pose * shape_pose(object, "primitive_poses", k, np, "primitives")));
    for (std::size_t k = 0; k < nm; ++k)
      shapes.push_back(mesh_obstacle(object["meshes"].at(k),
                                     object_pose * shape_pose(object, "mesh_poses", k, nm, "meshes"), triangles));
    if (shapes.empty()) object.fail("has no primitives and no meshes");
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      Obstacle& o = shapes[k];
      o.name = shapes.size() == 1 ? id : id + "/" + std::to_string(k);
      if (!names.insert(o.name).second) object["id"].fail("duplicate object id '" + id + "'");
      update_bound(o);
      scene.obstacles.push_back(std::move(o));
    }
    if (scene.obstacles.size() > static_cast<std::size_t>(kMaxObstacles))
      object.fail("brings the scene to " + std::to_string(scene.obstacles.size()) +
                  " obstacles, above the largest supported " + std::to_string(kMaxObstacles) + " (kMaxObstacles)");
  }
  return scene;
}

}  // namespace knotspan
