// Issue 14 "Reach", tools: --tool attaches a tool file, every report names it, trajectory.json records it
// with its hash, and verify refuses a changed or different tool. A scene's robot.tool attaches one too;
// --tool replaces it, said so in the report.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_support.hpp"

namespace knotspan::test {
namespace {

namespace fs = std::filesystem;
constexpr int kOk = 0, kBadInput = 2;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Tools, PlanRecordsTheToolAndVerifyRunsOnItAndRefusesAChangedOne) {
  const std::string dir = temp_dir("cli_tool");
  const std::string tool = dir + "/gripper.yaml";
  fs::copy_file(source_path("models/tools/gripper_2f85.yaml"), tool);
  const std::string out = dir + "/plan";
  CliResult p = run_knotspan("plan --task 11 --tool " + tool + " --out " + out + " --json");
  ASSERT_EQ(p.code, kOk) << p.out;
  const nlohmann::json t = read_json(out + "/trajectory.json");
  EXPECT_EQ(t["robot"]["tool"]["path"], fs::absolute(tool).lexically_normal().string());
  EXPECT_EQ(t["robot"]["tool"]["hash"].get<std::string>().rfind("fnv1a64:", 0), 0u);

  // verify without flags: the recorded tool, named in the report's list of files.
  CliResult v = run_knotspan("verify " + out + "/trajectory.json --no-plot");
  EXPECT_EQ(v.code, kOk) << v.out;
  EXPECT_TRUE(contains(v.out, ", tool " + fs::absolute(tool).lexically_normal().string() +
                                  ", payload none declared (recorded in"))
      << v.out;
  const nlohmann::json report = read_json(out + "/verify.json");
  ASSERT_FALSE(report["notes"].empty());
  EXPECT_TRUE(contains(report["notes"][0].get<std::string>(),
                       ", tool " + fs::absolute(tool).lexically_normal().string()))
      << report.dump();

  // The same plan without the tool is another problem: refused, naming the tool.
  const std::string bare_out = dir + "/bare";
  CliResult b = run_knotspan("plan --task 11 --out " + bare_out);
  ASSERT_EQ(b.code, kOk) << b.out;
  EXPECT_FALSE(read_json(bare_out + "/trajectory.json")["robot"].contains("tool"));
  CliResult w = run_knotspan("verify " + bare_out + "/trajectory.json --no-plot --tool " + tool);
  EXPECT_EQ(w.code, kBadInput) << w.out;
  EXPECT_TRUE(contains(w.out, "tool " + tool + " is not the recorded none")) << w.out;

  // The tool file edited since planning (a heavier gripper).
  edit_file(tool, "mass: 0.925", "mass: 1.925");
  CliResult c = run_knotspan("verify " + out + "/trajectory.json --no-plot --out " + dir + "/check");
  EXPECT_EQ(c.code, kBadInput) << c.out;
  EXPECT_TRUE(contains(c.out, "robot.tool: recorded file " + fs::absolute(tool).lexically_normal().string() +
                                  " changed since planning"))
      << c.out;
  EXPECT_FALSE(fs::exists(dir + "/check"));
  fs::remove_all(dir);
}

TEST(Tools, BadToolFileIsBadInputNamingTheFileAndField) {
  const std::string dir = temp_dir("cli_bad_tool");
  CliResult m = run_knotspan("info --tool " + dir + "/none.yaml");
  EXPECT_EQ(m.code, kBadInput) << m.out;
  EXPECT_TRUE(contains(m.out, dir + "/none.yaml")) << m.out;
  const std::string tool = dir + "/g.yaml";
  fs::copy_file(source_path("models/tools/gripper_2f85.yaml"), tool);
  edit_file(tool, "name: gripper_2f85", "name: gripper_2f85\nlink: wrist_7_link");
  CliResult l = run_knotspan("info --tool " + tool);
  EXPECT_EQ(l.code, kBadInput) << l.out;
  EXPECT_TRUE(contains(l.out, tool + ": link: unknown link 'wrist_7_link'")) << l.out;
  fs::remove_all(dir);
}

// A copy of the kitchen whose robot block names a copy of the gripper beside it (tools/g.yaml).
std::string scene_with_tool(const std::string& dir) {
  fs::create_directories(dir + "/tools");
  fs::copy_file(source_path("models/tools/gripper_2f85.yaml"), dir + "/tools/g.yaml");
  fs::copy_file(source_path("scenes/kitchen.yaml"), dir + "/kitchen.yaml");
  edit_file(dir + "/kitchen.yaml", "robot:\n", "robot:\n  tool: tools/g.yaml\n");
  return dir + "/kitchen.yaml";
}

TEST(Tools, SceneNamesTheToolRelativeToItselfAndThePlanRecordsIt) {
  const std::string dir = temp_dir("cli_scene_tool");
  const std::string scene = scene_with_tool(dir), tool = dir + "/tools/g.yaml";
  CliResult i = run_knotspan("info --scene " + scene);
  EXPECT_EQ(i.code, kOk) << i.out;
  EXPECT_TRUE(contains(i.out, ", tool " + tool +
                                  ", payload none declared (default robot; tool: robot.tool of the scene file " +
                                  scene + ")"))
      << i.out;
  EXPECT_TRUE(contains(i.out, "tool gripper_2f85 on tool0: 0.925 kg")) << i.out;
  const std::string out = dir + "/plan";
  CliResult p = run_knotspan("plan --task 11 --scene " + scene + " --out " + out + " --json");
  ASSERT_EQ(p.code, kOk) << p.out;
  const nlohmann::json summary = nlohmann::json::parse(p.out.substr(p.out.find('{')));
  EXPECT_EQ(summary["models"]["robot"]["tool"], tool);
  EXPECT_EQ(summary["models"]["robot"]["tool_origin"], "robot.tool of the scene file " + scene);
  EXPECT_EQ(read_json(out + "/trajectory.json")["robot"]["tool"]["path"], tool);
  // verify takes the recorded tool (the same file here) and says so.
  CliResult v = run_knotspan("verify " + out + "/trajectory.json --no-plot");
  EXPECT_EQ(v.code, kOk) << v.out;
  EXPECT_TRUE(contains(v.out, "; tool: recorded in " + out + "/trajectory.json")) << v.out;
  fs::remove_all(dir);
}

TEST(Tools, ToolFlagReplacesTheScenesToolAndSaysSo) {
  const std::string dir = temp_dir("cli_scene_tool_flag");
  const std::string scene = scene_with_tool(dir);
  const std::string other = dir + "/other.yaml";
  fs::copy_file(source_path("models/tools/gripper_2f85.yaml"), other);
  edit_file(other, "mass: 0.925", "mass: 1.5");
  CliResult i = run_knotspan("info --scene " + scene + " --tool " + other);
  EXPECT_EQ(i.code, kOk) << i.out;
  EXPECT_TRUE(contains(i.out, ", tool " + other +
                                  ", payload none declared (default robot, --side/--srdf/--tool; tool: --tool, "
                                  "replacing robot.tool " + dir + "/tools/g.yaml of the scene file " + scene + ")"))
      << i.out;
  EXPECT_TRUE(contains(i.out, "1.500 kg")) << i.out;
  // --tool naming the scene's own tool replaces nothing.
  CliResult same = run_knotspan("info --scene " + scene + " --tool " + dir + "/tools/g.yaml");
  EXPECT_TRUE(contains(same.out, "; tool: --tool)")) << same.out;
  fs::remove_all(dir);
}

TEST(Tools, ABadToolOfTheSceneNamesTheSceneFileAndField) {
  const std::string dir = temp_dir("cli_scene_bad_tool");
  const std::string scene = scene_with_tool(dir), tool = dir + "/tools/g.yaml";
  edit_file(tool, "tcp:", "tcpp:");  // a misspelt required field
  CliResult bad = run_knotspan("info --scene " + scene);
  EXPECT_EQ(bad.code, kBadInput) << bad.out;
  EXPECT_TRUE(contains(bad.out, scene + ": robot.tool: " + tool + ": ")) << bad.out;
  EXPECT_TRUE(contains(bad.out, "tcpp")) << bad.out;
  fs::remove(tool);
  CliResult missing = run_knotspan("info --scene " + scene);
  EXPECT_EQ(missing.code, kBadInput) << missing.out;
  EXPECT_TRUE(contains(missing.out, scene + ": robot.tool: " + tool + ": cannot open")) << missing.out;
  // --tool replaces the scene's tool, so the scene's missing file is not read.
  CliResult replaced = run_knotspan("info --scene " + scene + " --tool " +
                                    source_path("models/tools/gripper_2f85.yaml"));
  EXPECT_EQ(replaced.code, kOk) << replaced.out;
  edit_file(scene, "  tool: tools/g.yaml\n", "  tools: tools/g.yaml\n");
  CliResult misspelt = run_knotspan("info --scene " + scene);
  EXPECT_EQ(misspelt.code, kBadInput) << misspelt.out;
  EXPECT_TRUE(contains(misspelt.out, scene + ": robot.tools: unknown key 'tools' (did you mean 'tool'?)")) << misspelt.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace knotspan::test
