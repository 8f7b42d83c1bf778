// RobotModel::load: URDF (urdfdom) + side file (YAML) + SRDF (tinyxml2) -> one immutable serial-chain model.
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "planner/formats/file_formats.hpp"
#include "planner/robot/body_lumping.hpp"
#include "planner/robot/payload.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/util/captured_output.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/yaml_reader.hpp"

namespace knotspan {
namespace fs = std::filesystem;

namespace {

Eigen::Isometry3d to_iso(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

std::string resolve(const std::string& relative_to_file, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(relative_to_file).parent_path() / path).lexically_normal().string();
}

void require_readable(const std::string& file, const std::string& what) {
  std::ifstream in(file);
  if (!in) throw_input_error(file, "", "cannot open " + what + " for reading");
}

std::string default_side_path(const std::string& urdf) {
  fs::path p(urdf);
  return (p.parent_path() / (p.stem().string() + ".collision.yaml")).string();
}

void read_srdf(const std::string& file, RobotModel& model) {
  require_readable(file, "SRDF");
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS)
    throw_input_error(file, "line " + std::to_string(doc.ErrorLineNum()),
                      std::string("malformed XML: ") + doc.ErrorStr());
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw_input_error(file, "", "no <robot> element");
  // A misspelt element or attribute (<disable_colisions>, lnk2=) would drop a pair without a word: every
  // element must be one SRDF defines, and the attributes of what knotspan reads must be the declared ones.
  std::vector<std::string> element_names;
  for (const formats::XmlElement& x : formats::srdf_elements()) element_names.push_back(x.name);
  for (const auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string where =
        std::string("<") + e->Name() + "> (line " + std::to_string(e->GetLineNum()) + ")";
    const auto known = std::find_if(formats::srdf_elements().begin(), formats::srdf_elements().end(),
                                    [&](const formats::XmlElement& x) { return x.name == e->Name(); });
    if (known == formats::srdf_elements().end())
      throw_input_error(file, where, schema::unknown_key_message(e->Name(), element_names, "element"));
    if (known->attributes.empty()) continue;
    for (const auto* a = e->FirstAttribute(); a; a = a->Next())
      if (std::find(known->attributes.begin(), known->attributes.end(), a->Name()) == known->attributes.end())
        throw_input_error(file, where,
                          schema::unknown_key_message(a->Name(), known->attributes, "attribute"));
  }
  int index = 0;
  for (const auto* e = robot->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    std::string field =
        "disable_collisions[" + std::to_string(index++) + "] (line " + std::to_string(e->GetLineNum()) + ")";
    const char* a = e->Attribute("link1");
    const char* b = e->Attribute("link2");
    if (!a || !b) throw_input_error(file, field, "needs attributes link1 and link2");
    for (const char* l : {a, b})
      if (model.link_index(l) < 0) throw_input_error(file, field, std::string("unknown link '") + l + "'");
    model.disabled_link_pairs.emplace_back(a, b);
  }
}

// urdfdom builds its tree from the joints without asking whether they form one: a joint back to an earlier
// link (a second parent) or a cycle of joints detached from the root makes every walk down the tree endless.
// So the joints are checked to form a tree first, in one pass over them and one bounded walk from the root.
void check_tree(const urdf::ModelInterface& urdf, const std::string& file) {
  std::map<std::string, std::string> parent_joint;   // child link -> the joint that moves it
  std::multimap<std::string, std::string> children;  // parent link -> child links
  for (const auto& [name, joint] : urdf.joints_) {
    const std::string& child = joint->child_link_name;
    if (child == joint->parent_link_name)
      throw_input_error(file, "joint '" + name + "'",
                        "its parent and child are the same link '" + child + "'");
    const auto [it, fresh] = parent_joint.emplace(child, name);
    if (!fresh)
      throw_input_error(file, "link '" + child + "'",
                        "is the child of two joints, '" + it->second + "' and '" + name +
                            "': a kinematic loop (a URDF describes a tree; knotspan plans serial chains)");
    children.emplace(joint->parent_link_name, child);
  }
  std::set<std::string> reached;
  std::vector<std::string> stack{urdf.getRoot()->name};
  while (!stack.empty()) {
    const std::string link = stack.back();
    stack.pop_back();
    reached.insert(link);
    for (auto [it, end] = children.equal_range(link); it != end; ++it) stack.push_back(it->second);
  }
  for (const auto& [child, joint] : parent_joint)
    if (!reached.count(child))
      throw_input_error(file, "joint '" + joint + "'",
                        "link '" + child + "' is not below the root link '" + urdf.getRoot()->name +
                            "': its joints form a loop detached from the tree");
}

// The side file's joint_dynamics: a source, and per joint (or 'default') armature, viscous and Coulomb
// friction; a quantity it leaves out keeps the URDF's value (0 without one).
void read_joint_dynamics(const YamlField& side, RobotModel& model) {
  if (!side.has("joint_dynamics")) return;
  const YamlField jd = side["joint_dynamics"];
  model.drive_source = jd["source"].as_string();
  if (model.drive_source.empty()) jd["source"].fail("must say where the numbers come from (or that they are estimates)");
  const auto quantity = [&](const char* key, double JointDrive::*value) {
    if (!jd.has(key)) return;
    const YamlField field = jd[key];
    for (Body& b : model.bodies) {
      const std::string k = field.has(b.joint_name) ? b.joint_name : "default";
      if (!field.has(k)) continue;
      b.drive.*value = field[k].as_number();
      if (!(b.drive.*value >= 0.0)) field[k].fail("must be >= 0");
    }
    for (const std::string& k : field.keys())
      if (k != "default" && model.joint_index(k) < 0) field[k].fail("unknown joint '" + k + "'");
  };
  quantity("armature", &JointDrive::armature_kgm2);
  quantity("viscous_friction", &JointDrive::viscous_nms);
  quantity("coulomb_friction", &JointDrive::coulomb_nm);
  for (const Body& b : model.bodies)
    if (!(b.drive.coulomb_nm < b.limits.effort))
      jd.fail("coulomb_friction of joint '" + b.joint_name + "' leaves none of its " +
              std::to_string(b.limits.effort) + " N m effort limit");
}

void read_shapes(const YamlField& side, RobotModel& model) {
  std::set<std::string> names;
  // What every shape kind has: a unique name and the link (hence body) it is fixed to.
  auto start = [&](const YamlField& f) {
    CollisionShape s;
    s.name = f["name"].as_string();
    if (!names.insert(s.name).second) f["name"].fail("duplicate collision shape name '" + s.name + "'");
    s.link_name = f["link"].as_string();
    s.link = model.link_index(s.link_name);
    if (s.link < 0) f["link"].fail("unknown link '" + s.link_name + "'");
    s.body = model.links[s.link].body;
    return s;
  };
  auto add = [&](const YamlField& f, bool sphere) {
    CollisionShape s = start(f);
    const LinkFrame& lf = model.links[s.link];
    if (sphere) {
      s.p1 = s.p2 = lf.in_body * f["center"].as_vec3();
    } else {
      s.p1 = lf.in_body * f["p1"].as_vec3();
      s.p2 = lf.in_body * f["p2"].as_vec3();
    }
    s.radius = f["radius"].as_number();
    if (s.radius < 0.0) f["radius"].fail("must not be negative");
    s.self_only = f.has("self_only") ? f["self_only"].as_bool() : false;
    s.is_sphere = sphere;
    model.shapes.push_back(s);
  };
  if (side.has("capsules"))
    for (std::size_t i = 0; i < side["capsules"].size(); ++i) add(side["capsules"].at(i), false);
  if (side.has("spheres"))
    for (std::size_t i = 0; i < side["spheres"].size(); ++i) add(side["spheres"].at(i), true);
  // A box: centre, optional rpy (URDF's convention) and half extents along its own axes, in its link frame.
  auto add_box = [&](const YamlField& f) {
    CollisionShape s = start(f);
    const LinkFrame& lf = model.links[s.link];
    s.kind = RobotShapeKind::kBox;
    s.box_center = lf.in_body * f["center"].as_vec3();
    const Eigen::Matrix3d r =
        f.has("rpy") ? rotation_from_rpy(f["rpy"].as_vec3()) : Eigen::Matrix3d::Identity();
    s.box_rotation = lf.in_body.linear() * r;
    s.half_extents = f["half_extents"].as_vec3();
    if (!(s.half_extents.minCoeff() > 0.0)) f["half_extents"].fail("every half extent must be positive");
    s.p1 = s.p2 = s.box_center;
    s.self_only = f.has("self_only") ? f["self_only"].as_bool() : false;
    model.shapes.push_back(s);
  };
  if (side.has("boxes"))
    for (std::size_t i = 0; i < side["boxes"].size(); ++i) add_box(side["boxes"].at(i));
  if (model.shapes.empty()) side.fail("no collision shapes (capsules, spheres or boxes)");
  if (model.shapes.size() > static_cast<std::size_t>(kMaxShapes))
    side.fail("more than " + std::to_string(kMaxShapes) + " collision shapes");
}

// A link's mass and inertia as physics can hold them: finite, the mass in [0, kMaxLinkMass_kg] and every
// inertia entry within kMaxLinkInertia_kgm2 (a mass of 1e300 kg would pass through RNEA as overflow and print
// as a 300-digit number).
void check_inertial(const urdf::Inertial& in, const std::string& file, const std::string& link) {
  const std::string field = "link '" + link + "'.inertial";
  if (!std::isfinite(in.mass) || in.mass < 0.0 || in.mass > kMaxLinkMass_kg)
    throw_input_error(
        file, field + ".mass",
        number_text(in.mass) + " kg is not a mass in [0, " + number_text(kMaxLinkMass_kg) + "] kg");
  for (double v : {in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz})
    if (!std::isfinite(v) || std::abs(v) > kMaxLinkInertia_kgm2)
      throw_input_error(file, field + ".inertia",
                        number_text(v) + " kg m^2 is outside [-" + number_text(kMaxLinkInertia_kgm2) + ", " +
                            number_text(kMaxLinkInertia_kgm2) + "]");
}

// The tool becomes a link welded to its mount link; the TCP moves to the tool's TCP point, its mass joins
// the mount link's body and its shapes follow the robot's (named "<tool>/<shape>").
void attach_tool(const Tool& tool, RobotModel& model) {
  const int mount = tool.mount_link.empty() ? model.tcp_link : model.link_index(tool.mount_link);
  if (mount < 0)
    throw_input_error(tool.file, "link", "unknown link '" + tool.mount_link + "' (robot " + model.name + ")");
  const LinkFrame mount_frame = model.links[mount];
  const std::string mount_field = tool.mount_link.empty() ? "link (default: the robot's TCP link)" : "link";
  if (mount_frame.body < 0)
    throw_input_error(tool.file, mount_field,
                      "link '" + mount_frame.name +
                          "' does not move (fixed to the base): mount the tool on a link "
                          "of the arm");
  if (model.link_index(tool.name) >= 0)
    throw_input_error(tool.file, "name", "'" + tool.name + "' is already a link of robot " + model.name);
  const Eigen::Isometry3d in_body = mount_frame.in_body * tool.pose;
  model.tool_mount_link = mount;
  model.tool_link = static_cast<int>(model.links.size());
  model.links.push_back({tool.name, mount_frame.body, in_body});
  if (tool.mass > 0.0)
    lump_into(model.bodies[mount_frame.body], tool.mass, in_body * tool.com,
              in_body.linear() * tool.inertia_com * in_body.linear().transpose());
  model.tcp_link = model.tool_link;
  model.tcp_point = tool.tcp;
  model.tcp_body = mount_frame.body;
  model.tcp_in_body = in_body * tool.tcp;
  const std::size_t total = model.shapes.size() + tool.shapes.size();
  if (total > static_cast<std::size_t>(kMaxShapes))
    throw_input_error(tool.file, "capsules/spheres/boxes",
                      std::to_string(tool.shapes.size()) + " tool shapes and the robot's " +
                          std::to_string(model.shapes.size()) + " make more than " +
                          std::to_string(kMaxShapes));
  for (const ToolShape& t : tool.shapes) {
    CollisionShape s;
    s.name = tool.name + "/" + t.name;
    s.link_name = tool.name;
    s.link = model.tool_link;
    s.body = mount_frame.body;
    s.p1 = in_body * t.p1;
    s.p2 = in_body * t.p2;
    s.radius = t.radius;
    s.is_sphere = t.is_sphere;
    s.kind = t.kind;
    s.box_center = in_body * t.box_center;
    s.box_rotation = in_body.linear() * t.box_rotation;
    s.half_extents = t.half_extents;
    s.on_tool = true;
    model.shapes.push_back(s);
  }
  model.tool = tool;
}

void build_pairs(RobotModel& model) {
  auto disabled = [&](const std::string& a, const std::string& b) {
    for (const auto& [x, y] : model.disabled_link_pairs)
      if ((x == a && y == b) || (x == b && y == a)) return true;
    return false;
  };
  for (int i = 0; i < static_cast<int>(model.shapes.size()); ++i) {
    const CollisionShape& a = model.shapes[i];
    if (!a.self_only) model.external_shapes.push_back(i);
    for (int j = i + 1; j < static_cast<int>(model.shapes.size()); ++j) {
      const CollisionShape& b = model.shapes[j];
      // Shapes on one rigid body keep their distance whatever q is.
      if (a.body == b.body || a.link_name == b.link_name) continue;
      if (disabled(a.link_name, b.link_name)) continue;
      // A tool touches the link it is mounted on by design and sits right next to the body before it
      // (the UR's wrist 2, the Panda's link 6); further links are checked like any other pair.
      if (a.on_tool != b.on_tool && (a.on_tool ? b : a).body == (a.on_tool ? a : b).body - 1) continue;
      model.self_pairs.emplace_back(i, j);
    }
  }
}

}  // namespace

RobotModel RobotModel::load(const RobotFiles& given, const Payload& payload) {
  RobotModel model;
  model.files = given;
  const std::string& urdf_file = given.urdf;
  require_readable(urdf_file, "URDF");
  urdf::ModelInterfaceSharedPtr urdf;
  {
    // urdfdom says why on its log (multi-line, on stderr): into the one-line error instead.
    const UrdfdomMessages said;
    urdf = urdf::parseURDFFile(urdf_file);
    if (!urdf)
      throw_input_error(
          urdf_file, "",
          "malformed URDF (urdfdom: " + (said.text().empty() ? "no reason given" : said.text()) + ")");
  }
  // urdfdom links own their children through shared_ptr, so a loop of joints (which urdfdom accepts when it
  // is detached from the root) would outlive this function; every exit drops those edges.
  struct ChildLinkReleaser {
    urdf::ModelInterfaceSharedPtr model;
    ~ChildLinkReleaser() {
      for (auto& entry : model->links_) entry.second->child_links.clear();
    }
  } release_child_links{urdf};
  check_tree(*urdf, urdf_file);
  model.name = urdf->getName();

  model.files.side = given.side.empty() ? default_side_path(urdf_file) : given.side;
  YamlField side = YamlField::load_file(model.files.side, formats::side_file());
  model.files.srdf = !given.srdf.empty() ? given.srdf
                     : side.has("srdf")  ? resolve(model.files.side, side["srdf"].as_string())
                                         : "";

  model.base_link = side.has("base_link") ? side["base_link"].as_string() : urdf->getRoot()->name;
  model.tip_link = side["tip_link"].as_string();
  if (!urdf->getLink(model.base_link)) side["base_link"].fail("unknown link '" + model.base_link + "'");
  if (!urdf->getLink(model.tip_link)) side["tip_link"].fail("unknown link '" + model.tip_link + "'");

  // The chain: walk from the tip up to the base.
  std::vector<urdf::JointConstSharedPtr> chain;
  for (auto link = urdf->getLink(model.tip_link); link->name != model.base_link;) {
    auto joint = link->parent_joint;
    if (!joint)
      side["tip_link"].fail("link '" + model.tip_link + "' is not below base link '" + model.base_link + "'");
    // urdfdom accepts a loop of joints that is detached from the root; walking up it would never end.
    if (chain.size() >= urdf->links_.size())
      throw_input_error(urdf_file, "joint '" + joint->name + "'",
                        "the joints above '" + model.tip_link + "' form a loop");
    chain.insert(chain.begin(), joint);
    link = urdf->getLink(joint->parent_link_name);
  }
  std::set<std::string> chain_joints;
  for (const auto& j : chain) chain_joints.insert(j->name);

  // Every link below the base: which body carries it, and where. Depth-first from the base.
  struct Pending {
    urdf::LinkConstSharedPtr link;
    int body;
    Eigen::Isometry3d in_body;
  };
  std::vector<Pending> stack{{urdf->getLink(model.base_link), -1, Eigen::Isometry3d::Identity()}};
  std::map<std::string, int> joint_body;
  // Bodies must follow chain order, so create them first.
  for (const auto& j : chain) {
    if (j->type == urdf::Joint::FIXED) continue;
    if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS)
      throw_input_error(urdf_file, "joint '" + j->name + "'",
                        "type not supported (revolute, continuous or fixed only)");
    if (model.dof() >= kMaxJoints)
      throw_input_error(urdf_file, "joint '" + j->name + "'",
                        "chain has more than " + std::to_string(kMaxJoints) + " moving joints");
    Body b;
    b.joint_name = j->name;
    b.link_name = j->child_link_name;
    Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (!(axis.norm() > 1e-9)) throw_input_error(urdf_file, "joint '" + j->name + "'.axis", "zero axis");
    b.axis = axis.normalized();
    if (j->type == urdf::Joint::REVOLUTE) {
      if (!j->limits)
        throw_input_error(urdf_file, "joint '" + j->name + "'", "revolute joint without <limit>");
      b.limits.lower = j->limits->lower;
      b.limits.upper = j->limits->upper;
      if (!(b.limits.lower < b.limits.upper))
        throw_input_error(urdf_file, "joint '" + j->name + "'.limit", "lower must be below upper");
    } else {
      b.limits.lower = -std::numeric_limits<double>::infinity();
      b.limits.upper = std::numeric_limits<double>::infinity();
    }
    if (!j->limits || !(j->limits->velocity > 0.0) || !(j->limits->effort > 0.0))
      throw_input_error(urdf_file, "joint '" + j->name + "'.limit",
                        "velocity and effort limits must be positive");
    b.limits.velocity = j->limits->velocity;
    b.limits.effort = j->limits->effort;
    if (j->dynamics) {  // MuJoCo's URDF import reads the same two numbers as damping and frictionloss
      b.drive.viscous_nms = j->dynamics->damping;
      b.drive.coulomb_nm = j->dynamics->friction;
      if (!(b.drive.viscous_nms >= 0.0 && b.drive.coulomb_nm >= 0.0 && std::isfinite(b.drive.viscous_nms) &&
            std::isfinite(b.drive.coulomb_nm)))
        throw_input_error(urdf_file, "joint '" + j->name + "'.dynamics", "damping and friction must be finite and >= 0");
      if (b.drive.any()) model.drive_source = "the URDF's <dynamics>";
    }
    joint_body[j->name] = model.dof();
    model.bodies.push_back(b);
  }
  if (model.dof() == 0)
    throw_input_error(urdf_file, "",
                      "no moving joint between '" + model.base_link + "' and '" + model.tip_link + "'");

  while (!stack.empty()) {
    Pending p = stack.back();
    stack.pop_back();
    model.links.push_back({p.link->name, p.body, p.in_body});
    for (const auto& joint : p.link->child_joints) {
      auto child = urdf->getLink(joint->child_link_name);
      Eigen::Isometry3d origin = p.in_body * to_iso(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::FIXED) {
        stack.push_back({child, p.body, origin});
      } else if (chain_joints.count(joint->name)) {
        Body& b = model.bodies[joint_body[joint->name]];
        b.origin_rotation = origin.linear();
        b.origin_translation = origin.translation();
        stack.push_back({child, joint_body[joint->name], Eigen::Isometry3d::Identity()});
      } else {
        throw_input_error(urdf_file, "joint '" + joint->name + "'",
                          "moving joint off the '" + model.base_link + "' -> '" + model.tip_link +
                              "' chain (serial chains only)");
      }
    }
  }

  // Lump every link's inertia into its body (parallel-axis theorem), in the body frame.
  for (const LinkFrame& lf : model.links) {
    auto link = urdf->getLink(lf.name);
    if (link->inertial) check_inertial(*link->inertial, urdf_file, lf.name);
    if (lf.body < 0 || !link->inertial || link->inertial->mass <= 0.0) continue;
    const auto& in = *link->inertial;
    Eigen::Isometry3d pose = lf.in_body * to_iso(in.origin);
    Eigen::Matrix3d local;
    local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    Eigen::Matrix3d rotated = pose.linear() * local * pose.linear().transpose();
    lump_into(model.bodies[lf.body], in.mass, pose.translation(), rotated);
  }

  // Acceleration limits: per joint name, or 'default'.
  YamlField acc = side["acceleration_limits"];
  for (Body& b : model.bodies) {
    std::string key = acc.has(b.joint_name) ? b.joint_name : "default";
    if (!acc.has(key)) acc.fail("no limit for joint '" + b.joint_name + "' and no 'default'");
    b.limits.acceleration = acc[key].as_number();
    if (!(b.limits.acceleration > 0.0)) acc[key].fail("must be positive");
  }
  for (const std::string& k : acc.keys())
    if (k != "default" && model.joint_index(k) < 0) acc[k].fail("unknown joint '" + k + "'");
  // Jerk and torque-rate limits: optional (absent: no such rows), and then for every joint as the
  // acceleration limits are.
  const auto optional_limits = [&](const char* key, double JointLimits::*limit) {
    if (!side.has(key)) return;
    YamlField field = side[key];
    for (Body& b : model.bodies) {
      const std::string k = field.has(b.joint_name) ? b.joint_name : "default";
      if (!field.has(k)) field.fail("no limit for joint '" + b.joint_name + "' and no 'default'");
      b.limits.*limit = field[k].as_number();
      if (!(b.limits.*limit > 0.0) || !std::isfinite(b.limits.*limit)) field[k].fail("must be positive and finite");
    }
    for (const std::string& k : field.keys())
      if (k != "default" && model.joint_index(k) < 0) field[k].fail("unknown joint '" + k + "'");
  };
  optional_limits("jerk_limits", &JointLimits::jerk);
  optional_limits("torque_rate_limits", &JointLimits::torque_rate);
  read_joint_dynamics(side, model);

  YamlField tcp = side["tcp"];
  std::string tcp_link = tcp["link"].as_string();
  model.tcp_link = model.link_index(tcp_link);
  if (model.tcp_link < 0) tcp["link"].fail("unknown link '" + tcp_link + "'");
  model.tcp_point = tcp.has("point") ? tcp["point"].as_vec3() : Eigen::Vector3d::Zero();
  model.tcp_body = model.links[model.tcp_link].body;
  model.tcp_in_body = model.links[model.tcp_link].in_body * model.tcp_point;
  model.tcp_speed_limit = tcp["speed_limit"].as_number();
  if (!(model.tcp_speed_limit > 0.0)) tcp["speed_limit"].fail("must be positive");

  read_shapes(side, model);
  model.files.tool = !given.tool.empty() ? given.tool
                     : side.has("tool")  ? resolve(model.files.side, side["tool"].as_string())
                                         : "";
  if (!model.files.tool.empty()) attach_tool(Tool::load(model.files.tool), model);
  attach_payload(payload, model);
  if (!model.files.srdf.empty()) read_srdf(model.files.srdf, model);
  build_pairs(model);
  return model;
}

int RobotModel::link_index(const std::string& n) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotModel::joint_index(const std::string& n) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].joint_name == n) return static_cast<int>(i);
  return -1;
}

#define KNOTSPAN_LIMIT_VECTOR(fn, expr)          \
  JointVector RobotModel::fn() const {           \
    JointVector v(dof());                        \
    for (int i = 0; i < dof(); ++i) v[i] = expr; \
    return v;                                    \
  }
KNOTSPAN_LIMIT_VECTOR(lower, bodies[i].limits.lower)
KNOTSPAN_LIMIT_VECTOR(upper, bodies[i].limits.upper)
KNOTSPAN_LIMIT_VECTOR(velocity_limit, bodies[i].limits.velocity)
KNOTSPAN_LIMIT_VECTOR(acceleration_limit, bodies[i].limits.acceleration)
KNOTSPAN_LIMIT_VECTOR(effort_limit, bodies[i].limits.effort)
KNOTSPAN_LIMIT_VECTOR(jerk_limit, bodies[i].limits.jerk)
KNOTSPAN_LIMIT_VECTOR(torque_rate_limit, bodies[i].limits.torque_rate)
#undef KNOTSPAN_LIMIT_VECTOR

std::vector<std::string> RobotModel::joint_names() const {
  std::vector<std::string> n;
  for (const Body& b : bodies) n.push_back(b.joint_name);
  return n;
}

}  // namespace knotspan
