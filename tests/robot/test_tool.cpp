// A tool file attached to an arm: where its TCP, mass and shapes end up, and a named error for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "planner/robot/dynamics.hpp"
#include "planner/robot/kinematics.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/robot/self_collision.hpp"
#include "planner/util/errors.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

namespace fs = std::filesystem;

const std::string& gripper_file() {
  static const std::string f = test::source_path("models/tools/gripper_2f85.yaml");
  return f;
}

RobotModel with_gripper(const std::string& robot = "ur5e") {
  return RobotModel::load(RobotFiles{test::source_path("models/" + robot + ".urdf"), "", "", gripper_file()});
}

JointVector random_q(const RobotModel& r, std::mt19937& rng) {
  JointVector q(r.dof());
  for (int i = 0; i < r.dof(); ++i)
    q[i] = std::uniform_real_distribution<double>(std::max(r.bodies[i].limits.lower, -M_PI),
                                                  std::min(r.bodies[i].limits.upper, M_PI))(rng);
  return q;
}

TEST(Tool, BecomesALinkOnTheFlangeCarryingTheTcpAndItsShapes) {
  const RobotModel bare = RobotModel::load(test::source_path("models/ur5e.urdf"));
  const RobotModel r = with_gripper();
  ASSERT_TRUE(r.tool.has_value());
  EXPECT_EQ(r.files.tool, gripper_file());
  EXPECT_EQ(r.links[r.tool_mount_link].name, "tool0");  // the side file's TCP link, as the tool names none
  EXPECT_EQ(r.links[r.tcp_link].name, "gripper_2f85");
  EXPECT_EQ(r.tcp_body, bare.tcp_body);
  EXPECT_LT((r.tcp_point - Eigen::Vector3d(0, 0, 0.15)).norm(), 1e-15);
  EXPECT_EQ(r.tcp_speed_limit, bare.tcp_speed_limit);  // the side file's limit, now at the tool point
  ASSERT_EQ(r.shapes.size(), bare.shapes.size() + 3);
  EXPECT_EQ(r.external_shapes.size(), bare.external_shapes.size() + 3);
  for (std::size_t s = bare.shapes.size(); s < r.shapes.size(); ++s) {
    EXPECT_TRUE(r.shapes[s].on_tool);
    EXPECT_EQ(r.shapes[s].name.rfind("gripper_2f85/", 0), 0u) << r.shapes[s].name;
    EXPECT_EQ(r.shapes[s].body, r.dof() - 1);
  }
  // Every robot shape keeps its place and the robot's own pairs are unchanged.
  for (std::size_t s = 0; s < bare.shapes.size(); ++s) {
    EXPECT_EQ(r.shapes[s].name, bare.shapes[s].name);
    EXPECT_EQ(r.shapes[s].p1, bare.shapes[s].p1);
  }
  int robot_pairs = 0;
  for (const auto& [a, b] : r.self_pairs) robot_pairs += !r.shapes[a].on_tool && !r.shapes[b].on_tool;
  EXPECT_EQ(robot_pairs, static_cast<int>(bare.self_pairs.size()));
}

TEST(Tool, ToolShapesSkipTheirOwnBodyAndItsNeighbourButMeetTheRest) {
  for (const char* robot : {"ur5e", "panda"}) {
    const RobotModel r = with_gripper(robot);
    const int mount_body = r.links[r.tool_mount_link].body;
    int tool_pairs = 0;
    for (const auto& [a, b] : r.self_pairs) {
      if (!r.shapes[a].on_tool && !r.shapes[b].on_tool) continue;
      const CollisionShape& other = r.shapes[a].on_tool ? r.shapes[b] : r.shapes[a];
      EXPECT_FALSE(other.on_tool) << robot;  // one rigid tool: no pairs within it
      EXPECT_LT(other.body, mount_body - 1) << robot << ": " << other.name;
      ++tool_pairs;
    }
    // Every tool shape against every robot shape two or more bodies up the chain (and the base).
    int expected = 0;
    for (const CollisionShape& s : r.shapes) expected += !s.on_tool && s.body < mount_body - 1;
    EXPECT_EQ(tool_pairs, 3 * expected) << robot;
    EXPECT_GT(tool_pairs, 0) << robot;
  }
}

// The TCP-speed row's speed is |v| of the tool point: against central differences of the tool point's
// position, itself rebuilt from the mount link's pose, the tool pose and the TCP (not from tcp_in_body).
TEST(Tool, TcpVelocityIsTheDerivativeOfTheToolPointPosition) {
  const RobotModel r = with_gripper();
  const Eigen::Isometry3d tool_pose = r.tool->pose;
  auto tool_point = [&](const JointVector& q) {
    FrameState fs;
    forward_kinematics(r, q.data(), fs);
    return Eigen::Vector3d(link_pose(r, fs, r.tool_mount_link) * (tool_pose * r.tool->tcp));
  };
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0, largest_offset = 0.0;
  const RobotModel bare = RobotModel::load(test::source_path("models/ur5e.urdf"));
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = random_q(r, rng);
    JointVector qd(r.dof());
    for (int i = 0; i < r.dof(); ++i) qd[i] = unit(rng) * r.bodies[i].limits.velocity;
    FrameState fs;
    forward_kinematics(r, q.data(), fs);
    EXPECT_LT((tcp_position(r, fs) - tool_point(q)).norm(), 1e-12);
    const double h = 1e-6;
    const Eigen::Vector3d fd = (tool_point(q + h * qd) - tool_point(q - h * qd)) / (2 * h);
    const Eigen::Vector3d v = tcp_velocity(r, fs, qd.data());
    worst = std::max(worst, (v - fd).norm() / std::max(1.0, fd.norm()));
    FrameState fb;
    forward_kinematics(bare, q.data(), fb);
    largest_offset = std::max(largest_offset, (v - tcp_velocity(bare, fb, qd.data())).norm());
  }
  EXPECT_LT(worst, 1e-7);
  EXPECT_GT(largest_offset, 0.2);  // 15 cm further out the speed really differs (m/s)
}

// The payload's gravity load is J(com)^T m (-g) on top of the bare arm's, for any pose: RNEA lumps it right.
TEST(Tool, PayloadAddsItsGravityLoadThroughTheComJacobian) {
  const RobotModel bare = RobotModel::load(test::source_path("models/ur5e.urdf"));
  const RobotModel r = with_gripper();
  const int n = r.dof();
  std::mt19937 rng(8);
  double worst = 0.0, largest = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = random_q(r, rng);
    JointVector with(n), without(n);
    gravity_torques(r, q.data(), with.data());
    gravity_torques(bare, q.data(), without.data());
    FrameState fs;
    forward_kinematics(r, q.data(), fs);
    const Eigen::Isometry3d tool = link_pose(r, fs, r.tool_link);
    const Eigen::Vector3d com_world = tool * r.tool->com;
    const Eigen::Vector3d com_in_body = r.links[r.tool_link].in_body * r.tool->com;
    EXPECT_LT((fs.point(r.tcp_body, com_in_body) - com_world).norm(), 1e-12);
    PointJacobian J;
    point_jacobian(r, fs, r.tcp_body, com_world, J);
    const JointVector expected = J.leftCols(n).transpose() * (-r.tool->mass * r.gravity);
    worst = std::max(worst, (with - without - expected).cwiseAbs().maxCoeff());
    largest = std::max(largest, expected.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(largest, 4.0);  // 0.925 kg at up to ~0.9 m: several N m
}

// A box on the tool: it rides on the mount link's body with the tool pose and its own rpy applied, and its
// MuJoCo-independent placement follows the tool link's FK.
TEST(Tool, BoxShapesSitOnTheToolLinkWithTheirOwnAxes) {
  const RobotModel r = RobotModel::load(RobotFiles{test::source_path("models/ur5e.urdf"), "", "",
                                                   test::source_path("tests/data/tools/box_palm_gripper.yaml")});
  int boxes = 0;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (std::size_t s = 0; s < r.shapes.size(); ++s) {
    if (r.shapes[s].kind != RobotShapeKind::kBox) continue;
    ++boxes;
    EXPECT_TRUE(r.shapes[s].on_tool);
    EXPECT_EQ(r.shapes[s].body, r.dof() - 1);
    const ToolShape& t = r.tool->shapes[s - (r.shapes.size() - r.tool->shapes.size())];
    EXPECT_EQ(t.kind, RobotShapeKind::kBox);
    for (int trial = 0; trial < 10; ++trial) {
      std::array<double, 6> q;
      for (double& x : q) x = u(rng);
      FrameState fs;
      forward_kinematics(r, q.data(), fs);
      const Eigen::Isometry3d tool = link_pose(r, fs, r.tool_link);
      const RobotShape w = world_shape(r, fs, static_cast<int>(s));
      ASSERT_EQ(w.kind, RobotShapeKind::kBox);
      EXPECT_LT((w.box().center - tool * t.box_center).norm(), 1e-12);
      EXPECT_LT((w.box().rotation - tool.linear() * t.box_rotation).norm(), 1e-12);
      EXPECT_EQ(w.box().half_extents, t.half_extents);
    }
  }
  EXPECT_EQ(boxes, 2);
  const auto palm = std::find_if(r.tool->shapes.begin(), r.tool->shapes.end(),
                                 [](const ToolShape& t) { return t.name == "palm"; });
  ASSERT_NE(palm, r.tool->shapes.end());
  EXPECT_LT((palm->box_rotation - rotation_from_rpy(Eigen::Vector3d(0, 0, 0.3))).norm(), 1e-15);
  EXPECT_EQ(palm->half_extents, Eigen::Vector3d(0.045, 0.035, 0.025));
}

TEST(Tool, SideFileNamesTheToolRelativeToItself) {
  const std::string dir = test::temp_dir("tool_side");
  for (const char* f : {"ur5e.urdf", "ur5e.srdf", "ur5e.collision.yaml"})
    fs::copy_file(test::source_path(std::string("models/") + f), dir + "/" + f);
  fs::create_directories(dir + "/tools");
  fs::copy_file(gripper_file(), dir + "/tools/g.yaml");
  std::ofstream(dir + "/ur5e.collision.yaml", std::ios::app) << "tool: tools/g.yaml\n";
  const RobotModel r = RobotModel::load(dir + "/ur5e.urdf");
  ASSERT_TRUE(r.tool.has_value());
  EXPECT_EQ(r.files.tool, dir + "/tools/g.yaml");
  EXPECT_EQ(r.links[r.tcp_link].name, "gripper_2f85");
  fs::remove_all(dir);
}

// Each malformed tool file names the tool file and the field.
class BrokenTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("tool");
    write(R"(name: g
pose: {xyz: [0, 0, 0.01], rpy: [0, 0, 1.5707963267948966]}
tcp: [0, 0, 0.15]
mass: 0.9
center_of_mass: [0, 0, 0.06]
inertia: {ixx: 0.0015, iyy: 0.0015, izz: 0.0007}
capsules:
  - {name: body, p1: [0, 0, 0.04], p2: [0, 0, 0.07], radius: 0.045}
spheres:
  - {name: tip, center: [0, 0, 0.15], radius: 0.02}
)");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& text) { std::ofstream(file()) << text; }
  std::string file() const { return dir_ + "/g.yaml"; }
  void replace(const std::string& from, const std::string& to) {
    std::ifstream in(file());
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto pos = text.find(from);
    ASSERT_NE(pos, std::string::npos) << from;
    text.replace(pos, from.size(), to);
    write(text);
  }
  RobotModel load() const {
    return RobotModel::load(RobotFiles{test::source_path("models/ur5e.urdf"), "", "", file()});
  }
  void expect_error(const std::string& field, const std::string& message_part) {
    try {
      load();
      FAIL() << "no error; expected one mentioning " << message_part;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("g.yaml"), std::string::npos) << m;
      EXPECT_NE(m.find(field), std::string::npos) << m;
      EXPECT_NE(m.find(message_part), std::string::npos) << m;
    }
  }
  std::string dir_;
};

TEST_F(BrokenTool, TheUnbrokenFileLoads) {
  const RobotModel r = load();
  EXPECT_EQ(r.shapes.size(), 10u);
  EXPECT_TRUE(r.shapes.back().is_sphere);
  // rpy = (0, 0, pi/2): the tool's x is the flange's y.
  EXPECT_LT((r.tool->pose.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
}
TEST_F(BrokenTool, MissingFile) {
  fs::remove(file());
  expect_error("g.yaml", "cannot open");
}
TEST_F(BrokenTool, MissingName) {
  replace("name: g\n", "");
  expect_error("name", "missing");
}
TEST_F(BrokenTool, MissingTcp) {
  replace("tcp: [0, 0, 0.15]\n", "");
  expect_error("tcp", "missing");
}
TEST_F(BrokenTool, TcpNotAPoint) {
  replace("tcp: [0, 0, 0.15]", "tcp: [0, 0.15]");
  expect_error("tcp", "3");
}
TEST_F(BrokenTool, NonFiniteNumber) {
  replace("xyz: [0, 0, 0.01]", "xyz: [0, .nan, 0.01]");
  expect_error("pose.xyz", "finite");
}
TEST_F(BrokenTool, UnknownMountLink) {
  replace("name: g\n", "name: g\nlink: wrist_9_link\n");
  expect_error("link", "unknown link 'wrist_9_link'");
}
TEST_F(BrokenTool, MountOnTheFixedBase) {
  replace("name: g\n", "name: g\nlink: base_link_inertia\n");
  expect_error("link", "does not move");
}
TEST_F(BrokenTool, NameOfAnExistingLink) {
  replace("name: g\n", "name: forearm_link\n");
  expect_error("name", "already a link");
}
TEST_F(BrokenTool, NegativeMass) {
  replace("mass: 0.9", "mass: -0.9");
  expect_error("mass", "-0.9 kg is not a mass in [0, 10000] kg");
}
TEST_F(BrokenTool, MassWithoutCentreOfMass) {
  replace("center_of_mass: [0, 0, 0.06]\n", "");
  expect_error("center_of_mass", "missing");
}
TEST_F(BrokenTool, InertiaWithoutMass) {
  replace("mass: 0.9\n", "");
  expect_error("center_of_mass", "without mass");
}
TEST_F(BrokenTool, InertiaNotPositive) {
  replace("izz: 0.0007", "izz: -0.0007");
  expect_error("inertia", "positive semi-definite");
}
TEST_F(BrokenTool, InertiaViolatesTriangleInequality) {
  replace("izz: 0.0007", "izz: 0.0040");
  expect_error("inertia", "triangle inequality");
}
TEST_F(BrokenTool, ZeroRadius) {
  replace("radius: 0.045", "radius: 0");
  expect_error("capsules[0].radius", "must be positive");
}
TEST_F(BrokenTool, CapsuleWithoutEnd) {
  replace("p2: [0, 0, 0.07], ", "");
  expect_error("capsules[0].p2", "missing");
}
TEST_F(BrokenTool, DuplicateShapeName) {
  replace("{name: tip,", "{name: body,");
  expect_error("spheres[0].name", "duplicate");
}
TEST_F(BrokenTool, NoShapes) {
  replace("capsules:\n  - {name: body, p1: [0, 0, 0.04], p2: [0, 0, 0.07], radius: 0.045}\n", "");
  replace("spheres:\n  - {name: tip, center: [0, 0, 0.15], radius: 0.02}\n", "");
  expect_error("g.yaml", "no collision shapes");
}
TEST_F(BrokenTool, NegativeHalfExtent) {
  replace("spheres:",
          "boxes:\n  - {name: b, center: [0, 0, 0.1], half_extents: [0.01, -0.01, 0.01]}\nspheres:");
  expect_error("boxes[0].half_extents", "must be positive");
}
TEST_F(BrokenTool, BoxWithoutHalfExtents) {
  replace("spheres:", "boxes:\n  - {name: b, center: [0, 0, 0.1]}\nspheres:");
  expect_error("boxes[0].half_extents", "missing");
}
TEST_F(BrokenTool, BoxWithARadius) {
  replace("spheres:",
          "boxes:\n  - {name: b, center: [0, 0, 0.1], half_extents: [0.01, 0.01, 0.01], radius: 0.01}\nspheres:");
  expect_error("boxes[0].radius", "unknown key 'radius'");
}
TEST_F(BrokenTool, MisspeltField) {
  replace("mass: 0.9", "mas: 0.9");
  expect_error("mas", "unknown key 'mas' (did you mean 'mass'?)");
}
TEST_F(BrokenTool, TooManyShapesWithTheRobots) {
  std::string many = "spheres:\n";
  for (int i = 0; i < 8; ++i)
    many += "  - {name: s" + std::to_string(i) + ", center: [0, 0, 0.15], radius: 0.02}\n";
  replace("spheres:\n  - {name: tip, center: [0, 0, 0.15], radius: 0.02}\n", many);
  expect_error("g.yaml", "more than 16");
}

}  // namespace
}  // namespace knotspan
