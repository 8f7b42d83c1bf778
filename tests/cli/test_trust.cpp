// Issue 11 "Trust": verify and render run on the model a plan was made for, scenes name their robot, a URDF
// needs no <mujoco> element, the verifier's bounds are options, and any planner's CSV can be verified.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <tuple>
#include <vector>

#include "cli_support.hpp"

namespace knotspan::test {
namespace {

namespace fs = std::filesystem;
constexpr int kOk = 0, kBadInput = 2, kFailedVerification = 4;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A stand-in for another robot with the UR5e's joint names: same arm, 1.5x its acceleration limits, so
// its plans are too fast for the UR5e.
std::string other_robot(const std::string& dir) {
  edit_file(dir + "/ur5e.collision.yaml", "default: 13.96", "default: 20.94");
  return dir + "/ur5e.urdf";
}

// Plans kitchen task 11 with the given model flags into <dir>/plan; asserts success.
std::string plan_into(const std::string& dir, const std::string& models, const std::string& extra = "") {
  const std::string out = dir + "/plan";
  CliResult r = run_knotspan("plan --task 11 " + models + " " + extra + " --out " + out);
  EXPECT_EQ(r.code, kOk) << r.out;
  return out;
}

TEST(Trust, VerifyWithoutFlagsRunsOnTheRecordedRobotNotTheDefault) {
  const std::string dir = model_copies("trust_recorded");
  const std::string robot = other_robot(dir);
  const std::string out = plan_into(dir, "--robot " + robot);
  const nlohmann::json t = read_json(out + "/trajectory.json");
  EXPECT_EQ(t["robot"]["urdf"]["path"], fs::absolute(robot).lexically_normal().string());
  EXPECT_EQ(t["robot"]["side"]["path"],
            fs::absolute(dir + "/ur5e.collision.yaml").lexically_normal().string());
  EXPECT_EQ(t["robot"]["urdf"]["hash"].get<std::string>().rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(t["scene"]["path"], source_path("scenes/kitchen.yaml"));

  CliResult r = run_knotspan("verify " + out + "/trajectory.json --no-plot");
  EXPECT_EQ(r.code, kOk) << r.out;
  EXPECT_TRUE(
      contains(r.out, "side " + dir + "/ur5e.collision.yaml, srdf " + dir +
                          "/ur5e.srdf, payload none declared (recorded in"))
      << r.out;
  // The same plan on the real UR5e exceeds its acceleration limits: the difference is refused ...
  CliResult d =
      run_knotspan("verify " + out + "/trajectory.json --no-plot --robot " + source_path("models/ur5e.urdf"));
  EXPECT_EQ(d.code, kBadInput) << d.out;
  EXPECT_TRUE(contains(d.out, "--robot: robot " + source_path("models/ur5e.urdf"))) << d.out;
  EXPECT_TRUE(contains(d.out, "acceleration limit of shoulder_pan_joint is 13.96, planned with 20.94"))
      << d.out;
  // ... and, forced, fails verification on the limit and says it was forced.
  CliResult f = run_knotspan("verify " + out + "/trajectory.json --no-plot --force-model --robot " +
                             source_path("models/ur5e.urdf"));
  EXPECT_EQ(f.code, kFailedVerification) << f.out;
  EXPECT_TRUE(contains(f.out, "forced model: robot")) << f.out;
  EXPECT_TRUE(contains(f.out, "joint_acceleration")) << f.out;
  const nlohmann::json v = read_json(out + "/verify.json");
  ASSERT_FALSE(v["notes"].empty());
  EXPECT_TRUE(contains(v["notes"][0].get<std::string>(), "forced model: ")) << v.dump();
}

TEST(Trust, ChangedOrMissingRecordedFilesAndADifferentSceneAreRefusedWithNothingWritten) {
  const std::string dir = model_copies("trust_changed");
  const std::string out = plan_into(dir, "--robot " + dir + "/ur5e.urdf --scene " + dir + "/kitchen.yaml");
  const std::string check = dir + "/verify_out";
  // A different scene on the command line.
  const std::string other_scene = temp_dir("trust_scene") + "/kitchen.yaml";
  fs::copy_file(dir + "/kitchen.yaml", other_scene);
  edit_file(other_scene, "half_extents: [0.36029, 0.06, 0.36242]", "half_extents: [0.36029, 0.07, 0.36242]");
  CliResult s = run_knotspan("verify " + out + "/trajectory.json --scene " + other_scene + " --out " + check);
  EXPECT_EQ(s.code, kBadInput) << s.out;
  EXPECT_TRUE(contains(s.out, "--scene: scene " + other_scene + " is not the recorded")) << s.out;
  // The recorded side file edited since planning.
  edit_file(dir + "/ur5e.collision.yaml", "speed_limit: 1.0 ", "speed_limit: 1.5 ");
  CliResult c = run_knotspan("verify " + out + "/trajectory.json --out " + check);
  EXPECT_EQ(c.code, kBadInput) << c.out;
  EXPECT_TRUE(
      contains(c.out, "robot.side: recorded file " + dir + "/ur5e.collision.yaml changed since planning"))
      << c.out;
  // The recorded scene deleted; render refuses too.
  fs::copy_file(source_path("models/ur5e.collision.yaml"), dir + "/ur5e.collision.yaml",
                fs::copy_options::overwrite_existing);
  fs::remove(dir + "/kitchen.yaml");
  CliResult m = run_knotspan("render " + out + "/trajectory.json --out " + check);
  EXPECT_EQ(m.code, kBadInput) << m.out;
  EXPECT_TRUE(contains(m.out, "recorded file " + dir + "/kitchen.yaml is missing")) << m.out;
  EXPECT_FALSE(fs::exists(check));
}

TEST(Trust, AnOlderTrajectoryWithoutHashesRunsOnTheFlagsAndSaysProvenanceIsMissing) {
  const std::string dir = temp_dir("trust_legacy");
  const std::string out = plan_into(dir, "");
  nlohmann::json t = read_json(out + "/trajectory.json");
  t["robot"] = source_path("models/ur5e.urdf");
  t["scene"] = source_path("scenes/kitchen.yaml");
  std::ofstream(out + "/old.json") << t.dump();
  CliResult r = run_knotspan("verify " + out + "/old.json --no-plot");
  EXPECT_EQ(r.code, kOk) << r.out;
  EXPECT_TRUE(contains(r.out, "records no robot or scene files with hashes")) << r.out;
}

TEST(Trust, ASceneNamingItsRobotIsPlannedWithThatRobotAndAConflictingRobotIsRefused) {
  const std::string dir = model_copies("trust_scene_robot");
  const std::string robot = other_robot(dir);
  edit_file(dir + "/kitchen.yaml", "robot:\n", "robot:\n  urdf: ur5e.urdf\n  side: ur5e.collision.yaml\n");
  CliResult info = run_knotspan("info --scene " + dir + "/kitchen.yaml");
  EXPECT_EQ(info.code, kOk) << info.out;
  EXPECT_TRUE(contains(info.out, "files: urdf " + robot + ", side " + dir + "/ur5e.collision.yaml, srdf " +
                                     dir + "/ur5e.srdf, payload none declared (robot named by the scene file"))
      << info.out;
  EXPECT_TRUE(contains(info.out, "20.94 rad/s^2")) << info.out;
  const std::string out = plan_into(dir, "--scene " + dir + "/kitchen.yaml");
  EXPECT_EQ(read_json(out + "/trajectory.json")["robot"]["side"]["path"], dir + "/ur5e.collision.yaml");
  CliResult j = run_knotspan("plan --task 11 --json --scene " + dir + "/kitchen.yaml --out " + dir + "/json");
  ASSERT_EQ(j.code, kOk) << j.out;
  const nlohmann::json summary = nlohmann::json::parse(j.out.substr(j.out.find('{')));
  EXPECT_EQ(summary["models"]["robot"]["side"], dir + "/ur5e.collision.yaml");
  EXPECT_EQ(summary["models"]["robot"]["srdf"], dir + "/ur5e.srdf");
  EXPECT_EQ(summary["models"]["scene"]["path"], dir + "/kitchen.yaml");
  EXPECT_TRUE(
      contains(summary["models"]["robot"]["origin"].get<std::string>(), "robot named by the scene file"));
  CliResult c = run_knotspan("plan --scene " + dir + "/kitchen.yaml --robot " +
                             source_path("models/ur5e.urdf") + " --out " + dir + "/never");
  EXPECT_EQ(c.code, kBadInput) << c.out;
  EXPECT_TRUE(contains(c.out, dir + "/kitchen.yaml: robot.urdf: names robot " + robot +
                                  " but the robot given is " + source_path("models/ur5e.urdf")))
      << c.out;
  EXPECT_FALSE(fs::exists(dir + "/never"));
}

TEST(Trust, UrdfWithoutMujocoElementPlansAndVerifiesAndAnUnbuildableOneWritesNothing) {
  const std::string dir = model_copies("trust_urdf");
  std::string urdf = read_text(dir + "/ur5e.urdf");
  const auto a = urdf.find("<mujoco>", urdf.find("<robot")), b = urdf.find("</mujoco>");
  urdf.erase(a, b + std::string("</mujoco>").size() - a);
  std::ofstream(dir + "/ur5e.urdf") << urdf;
  CliResult r = run_knotspan("plan-and-verify --task 11 --no-video --no-plot --robot " + dir +
                             "/ur5e.urdf --out " + dir + "/ok");
  EXPECT_EQ(r.code, kOk) << r.out;
  EXPECT_TRUE(contains(r.out, "PASSED in MuJoCo")) << r.out;
  // A mesh MuJoCo cannot find is an input problem, found before planning: nothing is written.
  edit_file(dir + "/ur5e.urdf", "<link name=\"shoulder_link\">",
            "<link name=\"shoulder_link\"><visual><geometry><mesh "
            "filename=\"no_such_mesh.stl\"/></geometry></visual>");
  CliResult m = run_knotspan("plan-and-verify --task 11 --no-video --robot " + dir + "/ur5e.urdf --out " +
                             dir + "/bad");
  EXPECT_EQ(m.code, kBadInput) << m.out;
  EXPECT_TRUE(contains(m.out, dir + "/ur5e.urdf: cannot build the MuJoCo model")) << m.out;
  EXPECT_FALSE(contains(m.out, "internal error")) << m.out;
  EXPECT_FALSE(fs::exists(dir + "/bad"));
}

// trajectory.csv with time divided by `speed` and qd, qdd scaled to match.
void speed_up_csv(const std::string& in, const std::string& out, double speed) {
  std::ifstream f(in);
  std::ofstream o(out);
  std::string header;
  std::getline(f, header);
  o << header << "\n";
  std::vector<double> scale;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) {
    const bool qdd = c.size() > 4 && c.compare(c.size() - 4, 4, "_qdd") == 0;
    const bool qd = !qdd && c.size() > 3 && c.compare(c.size() - 3, 3, "_qd") == 0;
    scale.push_back(c == "t" ? 1.0 / speed : qdd ? speed * speed : qd ? speed : 1.0);
  }
  o.precision(12);
  for (std::string line; std::getline(f, line);) {
    std::stringstream ls(line);
    std::size_t i = 0;
    for (std::string c; std::getline(ls, c, ','); ++i) o << (i ? "," : "") << std::stod(c) * scale[i];
    o << "\n";
  }
}

TEST(Trust, CsvOfAKnotspanPlanAt100HzPassesAndTwoPercentFasterFailsNamingTheLimit) {
  const std::string dir = temp_dir("trust_csv");
  const std::string out = plan_into(dir, "", "--csv-rate 100");
  const std::string models = " --robot " + source_path("models/ur5e.urdf") + " --scene " +
                             source_path("scenes/kitchen.yaml") + " --no-plot";
  CliResult r = run_knotspan("verify --csv " + out + "/trajectory.csv" + models);
  EXPECT_EQ(r.code, kOk) << r.out;
  EXPECT_TRUE(contains(r.out, "not planned by knotspan")) << r.out;
  EXPECT_EQ(read_json(out + "/verify.json")["limit_tolerance"].get<double>(), 1e-6);
  speed_up_csv(out + "/trajectory.csv", out + "/fast.csv", 1.02);
  CliResult f = run_knotspan("verify --csv " + out + "/fast.csv" + models);
  EXPECT_EQ(f.code, kFailedVerification) << f.out;
  // The 1 kHz command stream's differences (command_*) see the same overshoot as the physics (joint_*).
  EXPECT_TRUE(contains(f.out, "first: joint_acceleration") || contains(f.out, "first: joint_velocity") ||
              contains(f.out, "first: joint_torque") || contains(f.out, "first: command_acceleration") ||
              contains(f.out, "first: command_velocity"))
      << f.out;
  const nlohmann::json v = read_json(out + "/verify.json");
  ASSERT_FALSE(v["violations"].empty());
  EXPECT_GT(v["violations"][0]["ratio"].get<double>(), 1.0 + 1e-6);
  // A column that names no joint is bad input, named.
  std::ofstream(out + "/bad.csv") << "t,shoulder_pan_joint,elbow\n0,0,0\n";
  CliResult b = run_knotspan("verify --csv " + out + "/bad.csv" + models);
  EXPECT_EQ(b.code, kBadInput) << b.out;
  EXPECT_TRUE(contains(b.out, "bad.csv: header: column 'elbow' names no joint of the robot")) << b.out;
}

TEST(Trust, Ros2JointTrajectoryConverterFeedsVerifyCsv) {
  const std::string dir = temp_dir("trust_ros2");
  const std::string script = source_path("examples/ros2/joint_trajectory_to_csv.py");
  const std::string sample = source_path("examples/ros2/kitchen_task0_joint_trajectory.yaml");
  auto convert = [&](const std::string& in, const std::string& out) {
    const std::string cmd = "/usr/bin/python3 " + script + " " + in + " " + out + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    CliResult r;
    std::array<char, 4096> buf;
    while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
    const int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
  };
  CliResult c = convert(sample, dir + "/traj.csv");
  ASSERT_EQ(c.code, 0) << c.out;
  std::ifstream csv(dir + "/traj.csv");
  std::string header, first, line, last;
  std::getline(csv, header);
  std::getline(csv, first);
  while (std::getline(csv, line)) last = line;
  EXPECT_EQ(header.rfind("t,shoulder_pan_joint_q,", 0), 0u) << header;
  EXPECT_TRUE(contains(header, ",wrist_3_joint_qd,") && contains(header, ",wrist_3_joint_qdd")) << header;
  EXPECT_EQ(first.rfind("0.0,", 0), 0u) << first;
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), 1.07062213, 1e-9)
      << last;  // sec 1, nanosec 70622130
  CliResult v = run_knotspan("verify --csv " + dir + "/traj.csv --no-plot");
  EXPECT_EQ(v.code, kOk) << v.out;
  // Bad input: named, exit 2, no output file.
  std::string text = read_text(sample);
  text.replace(text.find("    nanosec: 70622130"), 21, "    nanosec: 0");
  std::ofstream(dir + "/bad.yaml") << text;
  CliResult b = convert(dir + "/bad.yaml", dir + "/bad.csv");
  EXPECT_EQ(b.code, kBadInput) << b.out;
  EXPECT_TRUE(contains(b.out, "bad.yaml: points[11].time_from_start: 1.0 s does not increase")) << b.out;
  EXPECT_FALSE(fs::exists(dir + "/bad.csv"));
}

TEST(Trust, EveryExportOfAPlanReadsBackThroughVerifyCsvAndPasses) {
  const std::string dir = temp_dir("trust_export");
  const std::string out = plan_into(dir, "");
  for (const auto& [format, file, form] :
       {std::tuple<const char*, const char*, const char*>{"csv", "stream.csv", "(CSV,"},
        {"ros2", "message.yaml", "(ROS 2 JointTrajectory YAML,"},
        {"urscript", "program.script", "(URScript servoj,"}}) {
    const std::string path = out + "/export/" + file;
    CliResult e = run_knotspan("export " + out + "/trajectory.json --format " + format + " --out " + path);
    ASSERT_EQ(e.code, kOk) << e.out;
    CliResult v = run_knotspan("verify --csv " + path + " --no-plot --out " + dir + "/verify_" + format);
    EXPECT_EQ(v.code, kOk) << format << ": " << v.out;
    EXPECT_TRUE(contains(v.out, form)) << v.out;
  }
  // The ROS 2 example message, read directly.
  CliResult r = run_knotspan("verify --csv " + source_path("examples/ros2/kitchen_task0_joint_trajectory.yaml") +
                             " --no-plot --out " + dir + "/verify_example");
  EXPECT_EQ(r.code, kOk) << r.out;
  // Bad flags before anything is read or written.
  CliResult g = run_knotspan("export " + out + "/trajectory.json --format urscript --gain 5 --out " + dir +
                             "/never.script");
  EXPECT_EQ(g.code, kBadInput) << g.out;
  EXPECT_TRUE(contains(g.out, "--gain: must be in [100, 2000]")) << g.out;
  EXPECT_FALSE(fs::exists(dir + "/never.script"));
}

TEST(Trust, VerifierBoundsAreOptionsAndThePhysicsTimeIsReported) {
  CliResult h = run_knotspan("verify --help");
  for (const char* flag : {"--limit-tolerance", "--max-torque-model-error", "--max-tcp-tracking-error",
                           "--no-plot", "--force-model", "--csv"})
    EXPECT_TRUE(contains(h.out, flag)) << flag;
  const std::string dir = temp_dir("trust_bounds");
  const std::string out = plan_into(dir, "");
  CliResult r = run_knotspan("verify " + out + "/trajectory.json --no-plot --max-torque-model-error 0.01");
  EXPECT_EQ(r.code, kFailedVerification) << r.out;
  EXPECT_TRUE(contains(r.out, "torque_model")) << r.out;
  const nlohmann::json v = read_json(out + "/verify.json");
  EXPECT_EQ(v["torque_model_error_bound"].get<double>(), 0.01);
  EXPECT_GT(v["physics_wall_s"].get<double>(), 0.0);
  EXPECT_LT(v["physics_wall_s"].get<double>(), 5.0);
  EXPECT_FALSE(fs::exists(out + "/verify.png"));
  CliResult bad = run_knotspan("verify " + out + "/trajectory.json --limit-tolerance -1");
  EXPECT_EQ(bad.code, kBadInput) << bad.out;
  EXPECT_TRUE(contains(bad.out, "--limit-tolerance: must be")) << bad.out;
}

}  // namespace
}  // namespace knotspan::test
