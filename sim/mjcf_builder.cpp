#include "sim/mjcf_builder.hpp"

#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>

#include "planner/robot/kinematics.hpp"
#include "sim/mjcf_import.hpp"
#include "sim/sim_error.hpp"

namespace knotspan {
namespace {

using tinyxml2::XMLElement;

// Contact bits: a robot geom touches a scene geom and nothing else; self contacts come from <pair>s only.
constexpr int kSceneBit = 1;
constexpr int kRobotBit = 2;

std::string vec(const Eigen::Vector3d& v) {
  return format_number(v.x()) + " " + format_number(v.y()) + " " + format_number(v.z());
}

std::string quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return format_number(q.w()) + " " + format_number(q.x()) + " " + format_number(q.y()) + " " +
         format_number(q.z());
}

XMLElement* child(XMLElement* parent, const char* tag) {
  XMLElement* e = parent->FirstChildElement(tag);
  return e ? e : parent->InsertNewChildElement(tag);
}

XMLElement* add(XMLElement* parent, const char* tag) {
  return parent->InsertNewChildElement(tag);
}

// Capsule a-b (a sphere when a == b) with the given radius; MuJoCo refuses zero-length fromto.
void set_capsule(XMLElement* g, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  if ((a - b).norm() < 1e-12) {
    g->SetAttribute("type", "sphere");
    g->SetAttribute("pos", vec(a).c_str());
  } else {
    g->SetAttribute("type", "capsule");
    g->SetAttribute("fromto", (vec(a) + " " + vec(b)).c_str());
  }
  g->SetAttribute("size", format_number(radius).c_str());
}

void set_margin(XMLElement* e, double margin_m) {
  e->SetAttribute("margin", format_number(margin_m).c_str());
  e->SetAttribute("gap", format_number(margin_m).c_str());
}

int mj_type(const char* xml_type) {
  const std::string t = xml_type ? xml_type : "sphere";  // MuJoCo's default geom type
  return t == "sphere"    ? mjGEOM_SPHERE
         : t == "capsule" ? mjGEOM_CAPSULE
         : t == "box"     ? mjGEOM_BOX
         : t == "cylinder" ? mjGEOM_CYLINDER
         : t == "mesh"    ? mjGEOM_MESH
                          : mjGEOM_NONE;
}

// A scene geom meets the robot's capsules, spheres and boxes: the margin if its pairs with capsules are exact.
double scene_margin_m(XMLElement* g, const SimOptions& o) {
  return mujoco_distance_is_exact(mjGEOM_CAPSULE, mj_type(g->Attribute("type"))) ? o.contact_margin_m : 0.0;
}

void make_visual_only(XMLElement* body) {
  for (XMLElement* g = body->FirstChildElement("geom"); g; g = g->NextSiblingElement("geom")) {
    g->SetAttribute("contype", 0);
    g->SetAttribute("conaffinity", 0);
    g->SetAttribute("group", kRobotVisualGroup);
  }
  for (XMLElement* b = body->FirstChildElement("body"); b; b = b->NextSiblingElement("body"))
    make_visual_only(b);
}

XMLElement* find_body(XMLElement* parent, const std::string& name) {
  for (XMLElement* b = parent->FirstChildElement("body"); b; b = b->NextSiblingElement("body")) {
    const char* n = b->Attribute("name");
    if (n && name == n) return b;
    if (XMLElement* found = find_body(b, name)) return found;
  }
  return nullptr;
}

// Axis-aligned bounds of the scene's obstacles and of the robot's reach around its base.
struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  void add(const Eigen::Vector3d& c, const Eigen::Vector3d& half) {
    lo = lo.cwiseMin(c - half);
    hi = hi.cwiseMax(c + half);
  }
};

Bounds scene_bounds(const RobotModel& robot, const Scene& scene) {
  Bounds b;
  for (const Obstacle& o : scene.obstacles) {
    if (o.kind == ObstacleKind::kBox) {
      b.add(o.box.center, o.box.rotation.cwiseAbs() * o.box.half_extents);
    } else if (o.kind == ObstacleKind::kSphere) {
      b.add(o.sphere.center, Eigen::Vector3d::Constant(o.sphere.radius));
    } else if (o.kind == ObstacleKind::kMesh) {
      b.add(o.mesh.bounds.center, o.mesh.bounds.rotation.cwiseAbs() * o.mesh.bounds.half_extents);
    } else if (o.kind == ObstacleKind::kOccupancy) {
      b.add(o.voxels.bounds.center, o.voxels.bounds.rotation.cwiseAbs() * o.voxels.bounds.half_extents);
    } else if (o.kind == ObstacleKind::kCylinder) {
      const Cylinder& c = o.cylinder;
      const Eigen::Vector3d axis = c.half_length * c.axis;
      b.add(c.center + axis, Eigen::Vector3d::Constant(c.radius));
      b.add(c.center - axis, Eigen::Vector3d::Constant(c.radius));
    } else {
      b.add(o.capsule.a, Eigen::Vector3d::Constant(o.capsule.radius));
      b.add(o.capsule.b, Eigen::Vector3d::Constant(o.capsule.radius));
    }
  }
  // Reach: base-to-TCP distance of the stretched-out zero pose, a fair bound for a serial arm.
  FrameState fs;
  const JointVector zero = JointVector::Zero(robot.dof());
  forward_kinematics(robot, zero.data(), fs);
  const double reach = (tcp_position(robot, fs) - robot.base_pose.translation()).norm();
  b.add(scene.base_pose.translation(), Eigen::Vector3d(reach, reach, reach * 0.5));
  return b;
}

void add_assets(XMLElement* root) {
  XMLElement* asset = child(root, "asset");
  XMLElement* sky = add(asset, "texture");
  sky->SetAttribute("type", "skybox");
  sky->SetAttribute("builtin", "gradient");
  sky->SetAttribute("rgb1", "0.55 0.65 0.78");
  sky->SetAttribute("rgb2", "0.12 0.14 0.18");
  sky->SetAttribute("width", 256);
  sky->SetAttribute("height", 256);
  XMLElement* grid = add(asset, "texture");
  grid->SetAttribute("name", "floor_grid");
  grid->SetAttribute("type", "2d");
  grid->SetAttribute("builtin", "checker");
  grid->SetAttribute("rgb1", "0.32 0.33 0.35");
  grid->SetAttribute("rgb2", "0.26 0.27 0.29");
  grid->SetAttribute("width", 256);
  grid->SetAttribute("height", 256);
  XMLElement* floor = add(asset, "material");
  floor->SetAttribute("name", "floor");
  floor->SetAttribute("texture", "floor_grid");
  floor->SetAttribute("texrepeat", "8 8");
  floor->SetAttribute("reflectance", "0");
}

void add_camera_and_lights(XMLElement* world, const RobotModel& robot, const Scene& scene) {
  const Bounds b = scene_bounds(robot, scene);
  const Eigen::Vector3d center = 0.5 * (b.lo + b.hi);
  const double radius = 0.5 * (b.hi - b.lo).norm();
  // Look over the robot's shoulder at the scene: from the side of the base away from the obstacles.
  Eigen::Vector3d away = scene.base_pose.translation() - center;
  away.z() = 0.0;
  if (away.norm() < 1e-6) away = -Eigen::Vector3d::UnitX();
  away.normalize();
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(away);
  const Eigen::Vector3d dir = (away + 0.45 * side + 0.75 * Eigen::Vector3d::UnitZ()).normalized();
  const double fovy = 45.0;
  // The bounding sphere of a box overestimates what must fit; 0.68 keeps the frame tight but complete.
  const double distance = 0.68 * radius / std::sin(0.5 * fovy * M_PI / 180.0);
  const Eigen::Vector3d pos = center + distance * dir;
  const Eigen::Vector3d forward = -dir;
  const Eigen::Vector3d x = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = x.cross(forward);
  XMLElement* cam = add(world, "camera");
  cam->SetAttribute("name", kOverviewCamera);
  cam->SetAttribute("mode", "fixed");
  cam->SetAttribute("pos", vec(pos).c_str());
  cam->SetAttribute("xyaxes", (vec(x) + " " + vec(y)).c_str());
  cam->SetAttribute("fovy", fovy);

  XMLElement* key = add(world, "light");
  key->SetAttribute("name", "key");
  key->SetAttribute("directional", "true");
  key->SetAttribute("pos", vec(center + Eigen::Vector3d(0, 0, 4)).c_str());
  key->SetAttribute("dir", vec((-dir + Eigen::Vector3d(0, 0, -2)).normalized()).c_str());
  key->SetAttribute("diffuse", "0.7 0.7 0.7");
  key->SetAttribute("castshadow", "false");

  XMLElement* floor = add(world, "geom");
  floor->SetAttribute("name", "floor");
  floor->SetAttribute("type", "plane");
  floor->SetAttribute("pos", vec(Eigen::Vector3d(center.x(), center.y(), b.lo.z() - 1e-3)).c_str());
  const double half = 0.75 * std::max(b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y());
  floor->SetAttribute("size", (format_number(half) + " " + format_number(half) + " 0.05").c_str());
  floor->SetAttribute("material", "floor");
  floor->SetAttribute("contype", 0);
  floor->SetAttribute("conaffinity", 0);
  floor->SetAttribute("group", kSceneGeomGroup);
}

// The mesh's world-frame vertices and faces inline, so the MJCF needs no file next to it and MuJoCo sees
// exactly the triangles the planner does (MuJoCo moves the mesh to its own inertial frame and places the
// geom to compensate). MuJoCo collides with the mesh's convex hull: a concave mesh is checked as its hull.
void add_mesh_geom(XMLElement* asset, XMLElement* g, const std::string& name, const Mesh& m) {
  std::string vertices, faces;
  for (const Eigen::Vector3d& v : m.vertices) vertices += (vertices.empty() ? "" : " ") + vec(v);
  for (const auto& t : m.triangles)
    faces += (faces.empty() ? "" : " ") + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
             std::to_string(t[2]);
  XMLElement* mesh = add(asset, "mesh");
  mesh->SetAttribute("name", name.c_str());
  mesh->SetAttribute("vertex", vertices.c_str());
  mesh->SetAttribute("face", faces.c_str());
  g->SetAttribute("type", "mesh");
  g->SetAttribute("mesh", name.c_str());
}

void set_scene_contact(XMLElement* g, const SimOptions& options) {
  g->SetAttribute("contype", kSceneBit);
  g->SetAttribute("conaffinity", kRobotBit);
  g->SetAttribute("group", kSceneGeomGroup);
  set_margin(g, scene_margin_m(g, options));
}

// One box geom per merged box of the map ("scene/<name>/<k>", so the verifier still names the obstacle), the
// boxes the planner measures against. Merged boxes rather than voxels keep MuJoCo's broad phase and the
// renderer to a few hundred geoms for a scanned table top instead of thousands.
void add_occupancy_geoms(XMLElement* world, const Obstacle& o, const SimOptions& options) {
  const VoxelMap& m = o.voxels;
  const std::string q = quat(m.rotation);
  for (std::size_t k = 0; k < m.boxes.size(); ++k) {
    XMLElement* g = add(world, "geom");
    g->SetAttribute("name", (std::string(kSceneGeomPrefix) + o.name + "/" + std::to_string(k)).c_str());
    g->SetAttribute("type", "box");
    g->SetAttribute("pos", vec(m.rotation * m.boxes[k].center + m.position).c_str());
    g->SetAttribute("quat", q.c_str());
    g->SetAttribute("size", vec(m.boxes[k].half).c_str());
    g->SetAttribute("rgba", "0.45 0.62 0.78 0.7");
    set_scene_contact(g, options);
  }
}

void add_obstacles(XMLElement* root, XMLElement* world, const Scene& scene, const SimOptions& options) {
  for (const Obstacle& o : scene.obstacles) {
    if (o.kind == ObstacleKind::kOccupancy) {
      add_occupancy_geoms(world, o, options);
      continue;
    }
    XMLElement* g = add(world, "geom");
    g->SetAttribute("name", (std::string(kSceneGeomPrefix) + o.name).c_str());
    if (o.kind == ObstacleKind::kBox) {
      g->SetAttribute("type", "box");
      g->SetAttribute("pos", vec(o.box.center).c_str());
      g->SetAttribute("quat", quat(o.box.rotation).c_str());
      g->SetAttribute("size", vec(o.box.half_extents).c_str());
    } else if (o.kind == ObstacleKind::kSphere) {
      set_capsule(g, o.sphere.center, o.sphere.center, o.sphere.radius);
    } else if (o.kind == ObstacleKind::kMesh) {
      add_mesh_geom(child(root, "asset"), g, std::string(kSceneGeomPrefix) + o.name, o.mesh);
    } else if (o.kind == ObstacleKind::kCylinder) {
      const Cylinder& c = o.cylinder;
      g->SetAttribute("type", "cylinder");
      g->SetAttribute(
          "fromto",
          (vec(c.center - c.half_length * c.axis) + " " + vec(c.center + c.half_length * c.axis)).c_str());
      g->SetAttribute("size", format_number(c.radius).c_str());
    } else {
      set_capsule(g, o.capsule.a, o.capsule.b, o.capsule.radius);
    }
    g->SetAttribute("rgba", "0.78 0.62 0.45 0.55");
    set_scene_contact(g, options);
  }
}

// A box geom: centre and axes in the parent body's frame, MuJoCo's size being the half extents.
void set_box(XMLElement* g, const Eigen::Vector3d& center, const Eigen::Matrix3d& rotation,
             const Eigen::Vector3d& half_extents) {
  g->SetAttribute("type", "box");
  g->SetAttribute("pos", vec(center).c_str());
  g->SetAttribute("quat", quat(rotation).c_str());
  g->SetAttribute("size", vec(half_extents).c_str());
}

// MuJoCo refuses a body whose inertia has an eigenvalue below ~1e-15 (a point mass: a tool or payload
// declared without inertia). Such an inertia gets kMinMujocoInertia on every axis; against the planner's
// exact zero that changes the torques by 1e-9 times the accelerations (under 1e-7 N m), far below what the
// tests hold MuJoCo's inverse dynamics to RNEA (1e-6 N m).
constexpr double kMinMujocoInertia_kgm2 = 1e-9;
void set_full_inertia(XMLElement* inertial, Eigen::Matrix3d I) {
  if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues().minCoeff() < kMinMujocoInertia_kgm2)
    I += kMinMujocoInertia_kgm2 * Eigen::Matrix3d::Identity();
  inertial->SetAttribute("fullinertia", (format_number(I(0, 0)) + " " + format_number(I(1, 1)) + " " +
                                         format_number(I(2, 2)) + " " + format_number(I(0, 1)) + " " +
                                         format_number(I(0, 2)) + " " + format_number(I(1, 2)))
                                            .c_str());
}

// The attached tool: a body welded to its mount link's body at the tool pose, carrying the tool's mass and
// visual copies of its shapes (the renderer draws group 1 as the robot; the collision geoms come with the
// robot's shapes, on this body, found by the tool's link name).
void add_tool_body(XMLElement* world, const RobotModel& robot) {
  if (!robot.tool) return;
  const Tool& tool = *robot.tool;
  const std::string& mount_name = robot.links[robot.tool_mount_link].name;
  XMLElement* mount = find_body(world, mount_name);
  if (!mount) throw SimError("tool '" + tool.name + "': mount link '" + mount_name + "' has no MuJoCo body");
  XMLElement* body = add(mount, "body");
  body->SetAttribute("name", tool.name.c_str());
  body->SetAttribute("pos", vec(tool.pose.translation()).c_str());
  body->SetAttribute("quat", quat(tool.pose.linear()).c_str());
  if (tool.mass > 0.0) {
    XMLElement* inertial = add(body, "inertial");
    inertial->SetAttribute("pos", vec(tool.com).c_str());
    inertial->SetAttribute("mass", format_number(tool.mass).c_str());
    set_full_inertia(inertial, tool.inertia_com);
  }
  for (const ToolShape& s : tool.shapes) {
    XMLElement* g = add(body, "geom");
    if (s.kind == RobotShapeKind::kBox)
      set_box(g, s.box_center, s.box_rotation, s.half_extents);
    else
      set_capsule(g, s.p1, s.p2, s.radius);
    g->SetAttribute("contype", 0);
    g->SetAttribute("conaffinity", 0);
    g->SetAttribute("group", kRobotVisualGroup);
    g->SetAttribute("density", 0);
    g->SetAttribute("rgba", "0.35 0.35 0.38 1");
  }
}

// The declared payload (payload.hpp): a massive body without geoms welded to the TCP link's body at the TCP
// point, axes the TCP link's, as the planner lumps it into the TCP's body.
void add_payload_body(XMLElement* world, const RobotModel& robot) {
  const Payload& p = robot.payload;
  if (!p.declared()) return;
  const LinkFrame& tcp_link = robot.links[robot.tcp_link];
  XMLElement* tcp_body = find_body(world, tcp_link.name);
  if (!tcp_body) throw SimError("payload: TCP link '" + tcp_link.name + "' has no MuJoCo body");
  XMLElement* body = add(tcp_body, "body");
  body->SetAttribute("name", kPayloadBody);
  body->SetAttribute("pos", vec(robot.tcp_point).c_str());
  XMLElement* inertial = add(body, "inertial");
  inertial->SetAttribute("pos", vec(p.com_m).c_str());
  inertial->SetAttribute("mass", format_number(p.mass_kg).c_str());
  set_full_inertia(inertial, p.inertia_kgm2);
}

void add_robot_shapes(XMLElement* root, XMLElement* world, const RobotModel& robot,
                      const SimOptions& options) {
  std::vector<bool> external(robot.shapes.size(), false);
  for (int i : robot.external_shapes) external[i] = true;
  for (std::size_t i = 0; i < robot.shapes.size(); ++i) {
    const CollisionShape& s = robot.shapes[i];
    XMLElement* body = find_body(world, s.link_name);
    if (!body)
      throw SimError("collision shape '" + s.name + "': link '" + s.link_name + "' has no MuJoCo body");
    // Shapes are stored in the body frame of the planner's lumped body; MuJoCo keeps every URDF link.
    const Eigen::Isometry3d link_from_body = robot.links[s.link].in_body.inverse();
    XMLElement* g = body->InsertNewChildElement("geom");
    g->SetAttribute("name", (std::string(kRobotGeomPrefix) + s.name).c_str());
    if (s.kind == RobotShapeKind::kBox)
      set_box(g, link_from_body * s.box_center, link_from_body.linear() * s.box_rotation, s.half_extents);
    else
      set_capsule(g, link_from_body * s.p1, link_from_body * s.p2, s.radius);
    g->SetAttribute("contype", external[i] ? kRobotBit : 0);
    g->SetAttribute("conaffinity", external[i] ? kSceneBit : 0);
    g->SetAttribute("group", kRobotCollisionGroup);
    g->SetAttribute("density", 0);
    g->SetAttribute("rgba", "0.9 0.3 0.2 0.35");
    set_margin(g, 0.0);  // the pair's margin comes from the scene geom (mjcf_builder.hpp)
  }
  XMLElement* contact = child(root, "contact");
  for (const auto& [a, b] : robot.self_pairs) {
    XMLElement* pair = add(contact, "pair");
    pair->SetAttribute("name", (robot.shapes[a].name + "|" + robot.shapes[b].name).c_str());
    pair->SetAttribute("geom1", (std::string(kRobotGeomPrefix) + robot.shapes[a].name).c_str());
    pair->SetAttribute("geom2", (std::string(kRobotGeomPrefix) + robot.shapes[b].name).c_str());
    const bool exact = robot.shapes[a].kind != RobotShapeKind::kBox || robot.shapes[b].kind != RobotShapeKind::kBox;
    set_margin(pair, exact ? options.contact_margin_m : 0.0);
  }
  const LinkFrame& tcp_link = robot.links[robot.tcp_link];
  XMLElement* tcp_body = find_body(world, tcp_link.name);
  if (!tcp_body) throw SimError("TCP link '" + tcp_link.name + "' has no MuJoCo body");
  XMLElement* site = tcp_body->InsertNewChildElement("site");
  site->SetAttribute("name", kTcpSite);
  site->SetAttribute("pos", vec(robot.tcp_point).c_str());
  site->SetAttribute("size", 0.01);
}

// The joints' drive (robot_model.hpp JointDrive) as MuJoCo's armature, damping and frictionloss, set on every
// joint so that MuJoCo runs exactly the planner's numbers (the URDF import's own values are replaced).
void set_joint_drives(XMLElement* world, const RobotModel& robot) {
  std::function<void(XMLElement*)> visit = [&](XMLElement* body) {
    for (XMLElement* j = body->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      const char* name = j->Attribute("name");
      const int i = name ? robot.joint_index(name) : -1;
      if (i < 0) continue;
      const JointDrive& d = robot.bodies[i].drive;
      j->SetAttribute("armature", format_number(d.armature_kgm2).c_str());
      j->SetAttribute("damping", format_number(d.viscous_nms).c_str());
      j->SetAttribute("frictionloss", format_number(d.coulomb_nm).c_str());
    }
    for (XMLElement* b = body->FirstChildElement("body"); b; b = b->NextSiblingElement("body")) visit(b);
  };
  visit(world);
}

void add_actuators(XMLElement* root, const RobotModel& robot) {
  XMLElement* actuator = child(root, "actuator");
  for (const Body& b : robot.bodies) {
    XMLElement* motor = add(actuator, "motor");
    motor->SetAttribute("name", b.joint_name.c_str());
    motor->SetAttribute("joint", b.joint_name.c_str());
    motor->SetAttribute("gear", 1);
    motor->SetAttribute("ctrllimited", "true");
    const std::string e = format_number(b.limits.effort);
    motor->SetAttribute("ctrlrange", ("-" + e + " " + e).c_str());
  }
}

}  // namespace

bool mujoco_distance_is_exact(int mj_type1, int mj_type2) {
  auto round = [](int t) { return t == mjGEOM_SPHERE || t == mjGEOM_CAPSULE; };
  auto exact_partner = [](int t) { return t == mjGEOM_SPHERE || t == mjGEOM_CAPSULE || t == mjGEOM_BOX; };
  return (round(mj_type1) && exact_partner(mj_type2)) || (round(mj_type2) && exact_partner(mj_type1));
}

std::string build_mjcf(const World& w, const SimOptions& options) {
  const RobotModel& robot = w.robot();
  const Scene& scene = w.scene();
  if (!(options.timestep_s > 0.0 && options.timestep_s <= 2e-3))
    throw SimError("sim timestep must be in (0, 0.002] s, got " + format_number(options.timestep_s));
  for (const int side : {options.offscreen_width, options.offscreen_height})
    if (side < 1 || side > kMaxOffscreenSide)
      throw SimError("offscreen framebuffer side must be in [1, " + std::to_string(kMaxOffscreenSide) +
                     "] pixels, got " + std::to_string(side));
  if (!(options.contact_margin_m >= 0.0)) throw SimError("contact margin must not be negative");
  tinyxml2::XMLDocument doc;
  const std::string imported = import_urdf_as_mjcf(robot.files.urdf);
  if (doc.Parse(imported.c_str()) != tinyxml2::XML_SUCCESS)
    throw SimError("cannot re-read the imported MJCF");
  XMLElement* root = doc.FirstChildElement("mujoco");
  root->SetAttribute("model", (robot.name + " in " + (scene.name.empty() ? "scene" : scene.name)).c_str());
  // Bodies without an <inertial> (frames like tool0) must stay massless, as in the planner.
  child(root, "compiler")->SetAttribute("inertiafromgeom", "false");
  XMLElement* option = child(root, "option");
  option->SetAttribute("timestep", format_number(options.timestep_s).c_str());
  option->SetAttribute("gravity", vec(robot.gravity).c_str());
  option->SetAttribute("integrator", "Euler");
  XMLElement* global = child(child(root, "visual"), "global");
  global->SetAttribute("offwidth", options.offscreen_width);
  global->SetAttribute("offheight", options.offscreen_height);
  add_assets(root);

  XMLElement* world = root->FirstChildElement("worldbody");
  XMLElement* robot_root = find_body(world, robot.base_link);
  if (!robot_root) throw SimError("base link '" + robot.base_link + "' has no MuJoCo body");
  make_visual_only(robot_root);
  XMLElement* mount = world->InsertNewChildElement("body");
  mount->SetAttribute("name", kBaseMountBody);
  mount->SetAttribute("pos", vec(scene.base_pose.translation()).c_str());
  mount->SetAttribute("quat", quat(scene.base_pose.linear()).c_str());
  mount->InsertEndChild(robot_root);  // moves the imported tree under the mount
  add_tool_body(world, robot);
  add_payload_body(world, robot);
  add_robot_shapes(root, world, robot, options);
  add_obstacles(root, world, scene, options);
  add_camera_and_lights(world, robot, scene);
  add_actuators(root, robot);
  if (std::any_of(robot.bodies.begin(), robot.bodies.end(), [](const Body& b) { return b.drive.any(); }))
    set_joint_drives(world, robot);

  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace knotspan
