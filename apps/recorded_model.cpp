#include "recorded_model.hpp"

#include <filesystem>
#include <sstream>

#include "planner/io/model_provenance.hpp"
#include "planner/util/content_hash.hpp"
#include "planner/util/errors.hpp"

namespace knotspan::cli {

namespace {

// Why the file on disk is not the recorded one; empty when it is.
// A scene's hash covers its mesh and occupancy-map files too.
std::string file_problem(const RecordedFile& f, bool scene = false) {
  if (f.path.empty()) return "";
  if (!std::filesystem::exists(f.path)) return "recorded file " + f.path + " is missing";
  const std::string now = scene ? scene_content_hash(f.path) : file_content_hash(f.path);
  if (now != f.hash)
    return "recorded file " + f.path + (scene ? " (or a mesh or map file it names)" : "") +
           " changed since planning (" + f.hash + ", now " + now + ")";
  return "";
}

// First difference in joints or limits between two robots; empty when they agree.
std::string model_difference(const RobotModel& given, const RobotModel& recorded) {
  if (given.joint_names() != recorded.joint_names()) return "joint names differ";
  std::ostringstream os;
  os.precision(10);
  for (int i = 0; i < given.dof(); ++i) {
    const JointLimits &a = given.bodies[i].limits, &b = recorded.bodies[i].limits;
    const std::pair<const char*, std::pair<double, double>> limits[] = {
        {"lower limit", {a.lower, b.lower}},
        {"upper limit", {a.upper, b.upper}},
        {"velocity limit", {a.velocity, b.velocity}},
        {"acceleration limit", {a.acceleration, b.acceleration}},
        {"effort limit", {a.effort, b.effort}}};
    for (const auto& [what, v] : limits)
      if (v.first != v.second) {
        os << what << " of " << given.bodies[i].joint_name << " is " << v.first << ", planned with "
           << v.second;
        return os.str();
      }
  }
  if (given.tcp_speed_limit != recorded.tcp_speed_limit) {
    os << "TCP speed limit is " << given.tcp_speed_limit << ", planned with " << recorded.tcp_speed_limit;
    return os.str();
  }
  return "";
}

std::string hash_difference(const char* what, const std::string& path, const RecordedFile& recorded,
                            bool scene = false) {
  const std::string now = path.empty() ? "" : scene ? scene_content_hash(path) : file_content_hash(path);
  if (now == recorded.hash) return "";
  return std::string(what) + " " + (path.empty() ? "none" : path) + " is not the recorded " +
         (recorded.path.empty() ? "none" : recorded.path) + " (content hash differs)";
}

}  // namespace

RecordedWorld world_for_trajectory(const std::string& file, const TrajectoryRecord& rec,
                                   const ModelArgs& args, bool force) {
  RecordedWorld out;
  const ModelProvenance& p = rec.models;
  if (!p.recorded) {
    out.world = load_world(args);
    out.notes.push_back(file + " records no robot or scene files with hashes (older format): ran on " +
                        robot_files_text(out.world.robot()) + " (" + origin_text(out.world) + ") and scene " +
                        out.world.scene().file + " (" + out.world.scene_origin + ")");
    return out;
  }
  // Missing or changed recorded files, for the parts the command line leaves to the record.
  ModelArgs use = args;
  std::vector<std::pair<std::string, std::string>> problems;  // field, what
  bool recorded_robot_usable = true, recorded_scene_usable = true;
  for (const auto& [field, f] : {std::pair<const char*, const RecordedFile*>{"robot.urdf", &p.urdf},
                                 {"robot.side", &p.side},
                                 {"robot.srdf", &p.srdf},
                                 {"robot.tool", &p.tool},
                                 {"scene", &p.scene}}) {
    const bool is_scene = std::string(field) == "scene";
    const std::string problem = file_problem(*f, is_scene);
    if (problem.empty()) continue;
    if (is_scene ? !args.scene.empty() : args.robot_given()) continue;  // replaced; compared below
    problems.emplace_back(field, problem);
    if (!std::filesystem::exists(f->path)) (is_scene ? recorded_scene_usable : recorded_robot_usable) = false;
  }
  if (!problems.empty() && !force)
    throw_input_error(file, problems.front().first,
                      problems.front().second + " (give --robot/--scene, or --force-model to run anyway)");
  for (const auto& pr : problems) out.notes.push_back("forced model: " + pr.second);
  out.forced = !problems.empty();
  // --side/--srdf/--tool alone replace those files of the recorded robot, not the robot.
  const bool recorded_urdf =
      args.robot.empty() && recorded_robot_usable && std::filesystem::exists(p.urdf.path);
  if (recorded_urdf) {
    use.robot = p.urdf.path;
    if (args.side.empty()) use.side = p.side.path;
    if (args.srdf.empty()) use.srdf = p.srdf.path;
  }
  // The tool planned with, unless --tool replaces it (a recorded robot or not: a tool fits any arm). Not
  // the scene's robot.tool: the record says which tool the plan had, none included.
  const bool recorded_tool = args.tool.empty() && !p.tool.path.empty() && std::filesystem::exists(p.tool.path);
  if (recorded_tool) use.tool = p.tool.path;
  use.scene_tool = false;
  // The payload planned for, unless --payload replaces it (compared below).
  if (args.payload.empty()) use.recorded_payload = rec.payload;
  if (args.scene.empty() && recorded_scene_usable) use.scene = p.scene.path;
  out.world = load_world(use);
  if (recorded_tool) out.world.tool_origin = "recorded in " + file;
  if (recorded_urdf)
    out.world.robot_origin =
        "recorded in " + file + (args.robot_given() ? ", with --side/--srdf/--tool" : "");
  if (args.scene.empty() && recorded_scene_usable) out.world.scene_origin = "recorded in " + file;
  if (args.payload.empty() && rec.payload.declared()) out.world.payload_origin = "recorded in " + file;

  // A robot or scene from the command line must be the model the plan was made for.
  std::vector<std::pair<std::string, std::string>> differences;  // flag, what
  if (args.robot_given()) {
    std::string what;
    if (!file_problem(p.urdf).empty() || !file_problem(p.side).empty() || !file_problem(p.srdf).empty() ||
        !file_problem(p.tool).empty()) {
      what = "the recorded robot files are missing or changed, so it cannot be compared";
    } else {
      const RobotModel recorded =
          RobotModel::load(RobotFiles{p.urdf.path, p.side.path, p.srdf.path, p.tool.path});
      what = model_difference(out.world.robot(), recorded);
    }
    const RobotFiles& f = out.world.robot().files;
    for (const std::string& d :
         {hash_difference("urdf", f.urdf, p.urdf), hash_difference("side", f.side, p.side),
          hash_difference("srdf", f.srdf, p.srdf), hash_difference("tool", f.tool, p.tool)})
      if (!d.empty()) what += (what.empty() ? "" : "; ") + d;
    if (!what.empty())
      differences.emplace_back(
          "--robot", "robot " + f.urdf + " is not the robot " + file + " was planned with: " + what);
  }
  if (out.world.robot().payload != rec.payload)
    differences.emplace_back("--payload", "payload " + payload_text(out.world.robot().payload) +
                                              " is not the payload " + file + " was planned for (" +
                                              payload_text(rec.payload) + ")");
  if (!args.scene.empty()) {
    const std::string d = hash_difference("scene", out.world.scene().file, p.scene, true);
    if (!d.empty()) differences.emplace_back("--scene", d + "; " + file + " was planned in another scene");
  }
  if (!differences.empty() && !force)
    throw_input_error("", differences.front().first,
                      differences.front().second + " (--force-model runs on it anyway)");
  for (const auto& d : differences) out.notes.push_back("forced model: " + d.second);
  out.forced = out.forced || !differences.empty();
  return out;
}

}  // namespace knotspan::cli
