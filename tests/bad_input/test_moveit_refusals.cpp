// Class of defect: a planning scene holding what knotspan cannot check (a cone, a plane, an octomap, an
// attached object, an edit instead of a scene) would plan around the rest as if the scene were complete.
// The rule: every such part is refused by its field, one line, exit 2, and the scene is not read at all; a
// frame the scene does not define and shape poses that do not pair with the shapes are refused alike.
#include <gtest/gtest.h>

#include <fstream>

#include "cli/cli_support.hpp"
#include "planner/scene/scene.hpp"
#include "support/input_error_message.hpp"

namespace knotspan {
namespace {

using test::message_of;

std::string good_scene() { return test::read_text(test::source_path("tests/data/moveit/shapes_scene.yaml")); }

// The shapes scene with one edit; the error of reading it.
std::string refusal_of(const std::string& tag, const std::string& from, const std::string& to) {
  const std::string path = test::temp_dir("moveit_" + tag) + "/scene.yaml";
  std::ofstream(path) << good_scene();
  test::edit_file(path, from, to);
  return message_of([&] { Scene::load(path); });
}

TEST(BadInputMoveItRefusals, EveryPartKnotspanCannotCheckIsRefusedByItsField) {
  struct Case {
    const char* tag;
    const char* from;
    const char* to;
    const char* field;
    const char* says;
  };
  const Case cases[] = {
      {"cone", "    - type: 3\n", "    - type: 4\n", "world.collision_objects[0].primitives[1].type", "cones (4) are not supported"},
      {"prism", "    - type: 3\n", "    - type: 5\n", "world.collision_objects[0].primitives[1].type", "prisms (5)"},
      {"plane", "    operation: 0\n", "    planes: [{coef: [0, 0, 1, 0]}]\n    operation: 0\n",
       "world.collision_objects[1].planes", "planes are infinite"},
      {"octomap", "data: []", "data: [1, 2, 3]", "world.octomap.octomap.data", "octomap is not read"},
      {"attached", "  attached_collision_objects: []\n",
       "  attached_collision_objects:\n  - {link_name: tool0, object: {id: cup, primitives: [{type: 2, dimensions: [0.04]}]}}\n",
       "robot_state.attached_collision_objects", "give what the robot holds as a tool file"},
      {"remove", "    operation: 0\n", "    operation: 1\n", "world.collision_objects[1].operation", "only ADD"},
      {"diff", "\nis_diff: false\n", "\nis_diff: true\n", "is_diff", "a diff is not a whole scene"},
      {"frame", "  - header: {frame_id: shelf}\n", "  - header: {frame_id: table_top}\n",
       "world.collision_objects[1].header", "frame 'table_top' is neither the planning frame 'world'"},
      {"poses", "    mesh_poses:\n    - position: {x: 0.0, y: 0.0, z: 0.0}\n      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}\n",
       "    mesh_poses: []\n", "world.collision_objects[1].mesh_poses", "0 poses for 1 meshes"},
      {"quaternion", "orientation: {x: 0.0, y: 0.0, z: 2.0, w: 2.0}", "orientation: {x: 0.0, y: 0.0, z: 0.0, w: 0.0}",
       "world.collision_objects[0].pose.orientation", "a zero quaternion"},
      {"dimensions", "dimensions: [0.2]", "dimensions: [0.2, 0.3]", "world.collision_objects[0].primitives[2].dimensions",
       "a sphere takes 1 dimensions"},
      {"two_joints", "joint_names: [virtual_joint]", "joint_names: [virtual_joint, other]",
       "robot_state.multi_dof_joint_state.joint_names", "one virtual joint"},
  };
  for (const Case& c : cases) {
    const std::string m = refusal_of(c.tag, c.from, c.to);
    EXPECT_NE(m.find(std::string(c.field) + ":"), std::string::npos) << c.tag << ": " << m;
    EXPECT_NE(m.find(c.says), std::string::npos) << c.tag << ": " << m;
    EXPECT_NE(m.find("scene.yaml"), std::string::npos) << c.tag << ": " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << c.tag << ": " << m;
  }
}

TEST(BadInputMoveItRefusals, TheCliRefusesThemWithExitTwo) {
  const std::string dir = test::temp_dir("moveit_cli");
  std::string text = good_scene();
  text.replace(text.find("    - type: 3\n"), 14, "    - type: 4\n");
  std::ofstream(dir + "/cone.yaml") << text;
  const test::CliResult r = test::run_knotspan("plan --task 0 --scene " + dir + "/cone.yaml --out " + dir + "/out");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("cones (4) are not supported"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/trajectory.json"));
}

}  // namespace
}  // namespace knotspan
