#pragma once
// What every subcommand shares: loading the robot, scene and task from the command line, and output helpers.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "planner/request/problem_options.hpp"
#include "planner/request/task_set.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"
#include "planner/solve/plan.hpp"
#include "planner/world/world.hpp"

namespace knotspan::cli {

// The shipped robots and scenes: <prefix>/share/knotspan when installed, else the source tree of the build.
std::string data_dir();
std::string default_path(const std::string& relative);

// Empty means "not given": load_world resolves the defaults, so a command can tell what the user chose.
struct ModelArgs {
  std::string robot, side, srdf, tool, scene;
  std::string payload;  // --payload MASS[,CX,CY,CZ[,IXX,IYY,IZZ,IXY,IXZ,IYZ]]
  // Not flags: false ignores the scene's robot.tool and robot.payload (a recorded plan runs with the tool
  // and payload its record names, or with none), and the payload a record names.
  bool scene_tool = true;
  std::optional<Payload> recorded_payload;
  void add(CLI::App& app);
  bool robot_given() const { return !robot.empty() || !side.empty() || !srdf.empty() || !tool.empty(); }
};

// The world a command runs in, and why those files.
struct LoadedWorld {
  World world;  // world.robot().files: the URDF, side file and SRDF actually loaded
  std::string robot_origin, scene_origin;  // why these files, e.g. "robot named by the scene file"
  std::string tool_origin;                 // why this tool (empty: no tool), e.g. "robot.tool of the scene ..."
  std::string payload_origin;              // why this payload (empty: none declared)
  const RobotModel& robot() const { return world.robot(); }
  const Scene& scene() const { return world.scene(); }
};
// The scene is --scene or scenes/kitchen.yaml. The robot is --robot if given, else the robot the scene
// names, else models/ur5e.urdf; --side/--srdf/--tool override the side file, SRDF and tool of whichever it is. A --robot
// that is not the robot the scene names is bad input naming both. The tool is --tool, else the scene's
// robot.tool, else the side file's `tool:`; tool_origin says which, and that --tool replaced the scene's. An
// error in a tool the scene names names the scene file and robot.tool. `given_by` describes explicit paths
// in the origins (default: the command-line flags). The World stands the robot on the scene's base pose.
LoadedWorld load_world(const ModelArgs& args, const std::string& given_by = "");

// robot_origin, and with a tool "; tool: <tool_origin>" and a payload "; payload: <payload_origin>": the
// parenthesis after robot_files_text.
std::string origin_text(const LoadedWorld& world);
// "urdf <path>, side <path>, srdf <path or none>[, tool <path>], payload <payload_text>" of a loaded robot.
std::string robot_files_text(const RobotModel& robot);
// The robot and scene files a command ran with, for --json summaries.
nlohmann::json world_json(const LoadedWorld& world);

struct TaskArgs {
  std::string tasks = default_path("scenes/kitchen_tasks.yaml");
  int task = 0;
  std::string start, goal, start_velocity, goal_velocity, start_acceleration, goal_acceleration;
  void add(CLI::App& app);
};
// The task by index from the task file, or from --start/--goal; checks lengths, finiteness and limits.
Task resolve_task(const TaskArgs& args, const RobotModel& robot);
// A start or goal in collision is bad input: names the robot shape and the obstacle.
void check_collision_free(const RobotModel& robot, const Scene& scene, const Task& task);

struct ProblemArgs {
  ProblemOptions options;
  std::string distance = "fast";
  std::string robust;  // --robust SPEC (robust_set.hpp); empty: the nominal plant
  void add(CLI::App& app);
  ProblemOptions resolve() const;  // parses the distance backend name; check_problem_options
};

// Help of --coarse-control (plan commands and bench).
inline constexpr const char* kCoarseControlHelp =
    "default guess, sqp: solve K >= 1.25 x this first with K/2 control points (down to this many), then K "
    "from that plan refitted; 0: every K directly";

inline constexpr const char* kRestorationHelp =
    "sqp with --guess paper (one guess, no other attempt): a plan whose samples miss a row is solved again "
    "from a point that IPOPT reaches from the same guess and that meets every row (costs seconds); auto: ipopt "
    "there and nothing elsewhere, ipopt: the same but only accepted there, none: never";

// --restoration's value for this resolved solver and guess mode: an explicit ipopt where it cannot act is
// rejected, naming the flag.
Restoration parse_restoration_flag(const std::string& value, Solver resolved, GuessMode guess, bool plain);

// A seed in [0, 2^64 - 1], in decimal; anything else (a sign, a fraction, a larger number) is bad input
// naming `flag`, never wrapped.
std::uint64_t parse_seed(const std::string& text, const std::string& flag);
// The flags the CLI's messages name for check_plan_options.
inline const PlanOptionNames kPlanFlagNames{
    "--restarts", "--attempt-threads", "--coarse-control", "--max-evaluations", "--time-limit", "--ftol",
    "--xtol"};

struct SolverArgs {
  PlanOptions options;
  std::string seed = "1";  // parse_seed
  std::string method = "spdup3";
  std::string guess = "default";
  std::string solver = "auto";
  std::string restoration = "auto";
  void add(CLI::App& app, bool with_guess);
  PlanOptions resolve() const;  // parses method and guess names and the seed
};

JointVector parse_joint_list(const std::string& text, int dof, const std::string& flag);

// "0,5,9-12" -> {0, 5, 9, 10, 11, 12}, each in [0, count).
std::vector<int> parse_index_list(const std::string& text, int count, const std::string& flag);

}  // namespace knotspan::cli
