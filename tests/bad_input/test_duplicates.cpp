// Class of defect: a name given twice, or a required name left out, was resolved silently (the first or the
// last one won, an omitted joint became 0), so another motion than the written one was planned and passed.
// The rule: a key is given once per mapping (YAML and JSON alike); a list of joint names is a permutation of
// the robot's joints; obstacle, shape, task and state names and CSV columns are unique. Each refusal is exit
// 2 naming the file, the path and the name.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "cli/cli_support.hpp"
#include "support/input_error_message.hpp"
#include "planner/io/trajectory_csv.hpp"
#include "planner/io/trajectory_io.hpp"
#include "planner/request/task_set.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"
#include "planner/util/errors.hpp"

namespace knotspan {
namespace {

using test::message_of;

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const RobotModel& ur5e() {
  static const RobotModel r = RobotModel::load(test::source_path("models/ur5e.urdf"));
  return r;
}

const char* kJoints = "[shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, ";

TEST(BadInputDuplicates, ATaskFileNamingAJointTwiceAndOmittingAnotherIsRefused) {
  const std::string dir = test::temp_dir("dup_tasks");
  const std::string twice =
      write(dir, "twice.yaml",
            std::string("joints: ") + kJoints +
                "wrist_2_joint]\ntasks:\n  - {start: [0, 0, 0, 0, 0, 0], goal: [0, 0, 0, 0, 0, 1]}\n");
  EXPECT_EQ(message_of([&] { TaskSet::load(twice, ur5e()); }),
            twice + ": joints[5]: joint 'wrist_2_joint' is listed twice");
  const std::string omitted = write(
      dir, "omitted.yaml",
      std::string("joints: ") + kJoints + "]\ntasks:\n  - {start: [0, 0, 0, 0, 0], goal: [0, 0, 0, 0, 1]}\n");
  EXPECT_EQ(message_of([&] { TaskSet::load(omitted, ur5e()); }),
            omitted + ": joints: does not list joint 'wrist_3_joint' of robot 'ur5e'");
  // The CLI refuses it too (plan reads the same reader), before planning anything.
  const test::CliResult r = test::run_knotspan("plan --tasks " + twice + " --task 0 --out " + dir + "/out");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("listed twice"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(BadInputDuplicates, TaskAndStateNamesAreUnique) {
  const std::string dir = test::temp_dir("dup_names");
  const std::string tail = "wrist_3_joint]\n";
  const std::string tasks =
      write(dir, "tasks.yaml",
            std::string("joints: ") + kJoints + tail +
                "tasks:\n  - {name: a, start: [0, 0, 0, 0, 0, 0], goal: [0, 0, 0, 0, 0, 1]}\n"
                "  - {name: a, start: [0, 0, 0, 0, 0, 0], goal: [0, 0, 0, 0, 1, 1]}\n");
  EXPECT_EQ(message_of([&] { TaskSet::load(tasks, ur5e()); }),
            tasks + ": tasks[1].name: duplicate task name 'a'");
  const std::string states = write(dir, "states.yaml",
                                   std::string("joints: ") + kJoints + tail +
                                       "states:\n  s: [0, 0, 0, 0, 0, 0]\n  s: [0, 0, 0, 0, 0, 1]\n"
                                       "tasks:\n  - {start: s, goal: s}\n");
  EXPECT_EQ(message_of([&] { TaskSet::load(states, ur5e()); }), states + ": states.s: duplicate key");
}

TEST(BadInputDuplicates, ObstacleAndShapeNamesAndRepeatedKeysAreRefused) {
  const std::string dir = test::temp_dir("dup_scene");
  const std::string ball = "  - {name: b, type: sphere, center: [1, 1, 1], radius: 0.1}\n";
  const std::string scene = write(dir, "s.yaml", "obstacles:\n" + ball + ball);
  EXPECT_EQ(message_of([&] { Scene::load(scene); }),
            scene + ": obstacles[1].name: duplicate obstacle name 'b'");
  const std::string key = write(dir, "k.yaml",
                                "obstacles:\n  - {name: b, type: sphere, center: [1, 1, 1], "
                                "radius: 0.1, center: [2, 2, 2]}\n");
  EXPECT_EQ(message_of([&] { Scene::load(key); }), key + ": obstacles[0].center: duplicate key");

  const std::string models = test::model_copies("dup_side");
  test::edit_file(models + "/ur5e.collision.yaml", "{name: elbow,", "{name: shoulder,");
  EXPECT_NE(message_of([&] {
              RobotModel::load(models + "/ur5e.urdf");
            }).find("capsules[2].name: duplicate collision shape name 'shoulder'"),
            std::string::npos);
}

TEST(BadInputDuplicates, ARepeatedKeyInATrajectoryIsRefused) {
  const std::string dir = test::temp_dir("dup_traj");
  const std::string path = dir + "/t.json";
  std::filesystem::copy_file(test::source_path("fuzz/corpus/trajectory/kitchen_task0_real"), path);
  // nlohmann would keep the second duration and plan nothing wrong-looking: the reader refuses both.
  test::edit_file(path, "\"duration_s\":", "\"duration_s\": 9.0, \"duration_s\":");
  EXPECT_EQ(message_of([&] { read_trajectory_json(path); }), path + ": duration_s: duplicate key");
}

TEST(BadInputDuplicates, CsvColumnsAreUnique) {
  const std::string dir = test::temp_dir("dup_csv");
  const std::string csv =
      write(dir, "t.csv",
            "t,shoulder_pan_joint,shoulder_lift_joint,elbow_joint,wrist_1_joint,wrist_2_joint,wrist_3_joint,"
            "elbow_joint_q\n0,0,0,0,0,0,0,0\n1,0,0,0,0,0,0,0\n");
  const std::string m = message_of([&] { read_trajectory_csv(csv, ur5e().joint_names()); });
  EXPECT_NE(m.find(csv + ": header: column 'elbow_joint_q' repeats elbow_joint"), std::string::npos) << m;
  // runs.csv (bench --from-csv) is read by its column names: a repeated one is refused.
  const std::string runs =
      write(dir, "runs.csv",
            "method,task,run,seed,success,success_loose,compute_s,gradient_s,constraint_s,"
            "solver_s,n_eval,duration_s,max_violation,min_clearance_m,task\n");
  const test::CliResult r = test::run_knotspan("bench --from-csv " + runs + " --out " + dir + "/b");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(runs + ": header: column 'task' appears twice"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace knotspan
