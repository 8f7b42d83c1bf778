#include "cli_common.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "planner/util/errors.hpp"
#include "planner/world/clearance.hpp"
#include "robot_names.hpp"

namespace knotspan::cli {

std::string data_dir() {
  // Installed, the data sits in <prefix>/share/knotspan beside <prefix>/bin/knotspan; a build tree uses the
  // source tree it was built from.
  static const std::string dir = [] {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      const std::filesystem::path share = exe.parent_path().parent_path() / "share" / "knotspan";
      if (std::filesystem::is_directory(share / "models", ec)) return share.string();
    }
    return std::string(KNOTSPAN_SOURCE_DIR);
  }();
  return dir;
}

std::string default_path(const std::string& relative) {
  return data_dir() + "/" + relative;
}

void ModelArgs::add(CLI::App& app) {
  app.add_option("--robot", robot,
                 "robot URDF, side file <stem>.collision.yaml next to it (default: the robot the scene "
                 "names, else models/ur5e.urdf)");
  app.add_option("--side", side, "robot side file (capsules, acceleration and TCP limits)");
  app.add_option("--srdf", srdf, "SRDF with the self-collision filter (default: named by the side file)");
  app.add_option("--tool", tool,
                 "tool file attached to the robot (e.g. models/tools/gripper_2f85.yaml; default: the scene's "
                 "robot.tool, else the side file's tool, if any; replacing one is said in the report): the "
                 "TCP and its speed limit move to the tool's TCP, its mass loads the joints, its shapes are "
                 "checked");
  app.add_option("--payload", payload,
                 "MASS[,CX,CY,CZ[,IXX,IYY,IZZ,IXY,IXZ,IYZ]]: what the robot carries at its TCP (kg; centre of "
                 "mass in m in the TCP frame, default the TCP; inertia about it in kg m^2, default 0); default: "
                 "the scene's robot.payload, else none");
  app.add_option("--scene", scene, "scene YAML (default: scenes/kitchen.yaml)");
}

namespace {

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  const bool same = std::filesystem::equivalent(a, b, ec);
  return ec ? std::filesystem::absolute(a).lexically_normal() ==
                  std::filesystem::absolute(b).lexically_normal()
            : same;
}

}  // namespace

LoadedWorld load_world(const ModelArgs& a, const std::string& given_by) {
  LoadedWorld w;
  // The flag is read before any file: a bad value is the flag's error, whatever the files hold.
  const bool payload_flag = !a.payload.empty();
  const Payload flag_payload = payload_flag ? parse_payload(a.payload, "--payload") : Payload{};
  const std::string scene_file = a.scene.empty() ? default_path("scenes/kitchen.yaml") : a.scene;
  Scene scene = Scene::load(scene_file);
  w.scene_origin = a.scene.empty() ? "default scene" : given_by.empty() ? "--scene" : given_by;
  // A bare shipped name ("ur10e") stands for models/<name>.urdf.
  const std::string robot = a.robot.empty() ? "" : resolve_robot_name(a.robot);
  RobotFiles files{robot, a.side, a.srdf, a.tool};
  const Scene& s = scene;
  if (!robot.empty()) {
    if (!s.robot_urdf.empty() && !same_file(robot, s.robot_urdf))
      throw_input_error(
          scene_file, "robot.urdf",
          "names robot " + s.robot_urdf + " but the robot given is " + robot + " (drop one of them)");
    w.robot_origin = given_by.empty() ? "--robot" : given_by;
  } else if (!s.robot_urdf.empty()) {
    files.urdf = s.robot_urdf;
    if (files.side.empty()) files.side = s.robot_side;
    if (files.srdf.empty()) files.srdf = s.robot_srdf;
    w.robot_origin = "robot named by the scene file " + scene_file;
  } else {
    files.urdf = default_path("models/ur5e.urdf");
    w.robot_origin = "default robot";
  }
  if (a.robot.empty() && (!a.side.empty() || !a.srdf.empty() || !a.tool.empty()))
    w.robot_origin += given_by.empty() ? ", --side/--srdf/--tool" : ", " + given_by;
  // The tool: --tool, else the scene's robot.tool, else (RobotModel::load) the side file's. The command line
  // wins as it does for --side and --srdf, but never unsaid: the origin names the scene's tool it replaced.
  const std::string scene_tool = a.scene_tool ? s.robot_tool : "";
  const std::string flag = given_by.empty() ? "--tool" : given_by;
  if (!a.tool.empty())
    w.tool_origin = scene_tool.empty() || same_file(a.tool, scene_tool)
                        ? flag
                        : flag + ", replacing robot.tool " + scene_tool + " of the scene file " + scene_file;
  else if (!scene_tool.empty())
    files.tool = scene_tool;
  // The payload: --payload, else the record's (recorded_payload), else the scene's robot.payload; the origin
  // says which, and that --payload replaced the scene's.
  Payload payload;
  const Payload scene_payload = a.scene_tool ? s.robot_payload : Payload{};
  if (payload_flag) {
    payload = flag_payload;
    w.payload_origin = !scene_payload.declared() || scene_payload == payload
                           ? "--payload"
                           : "--payload, replacing robot.payload of the scene file " + scene_file;
  } else if (a.recorded_payload) {
    payload = *a.recorded_payload;
  } else if (scene_payload.declared()) {
    payload = scene_payload;
    w.payload_origin = "robot.payload of the scene file " + scene_file;
  }
  RobotModel model;
  try {
    model = RobotModel::load(files, payload);
  } catch (const InputError& e) {
    // Every error of a tool file (unreadable, a bad field, a mount link this robot lacks) starts with its
    // path; one the scene named is the scene's error too.
    const std::string what = e.what();
    if (a.tool.empty() && !scene_tool.empty() && what.rfind(scene_tool, 0) == 0)
      throw_input_error(scene_file, "robot.tool", what);
    throw;
  }
  if (a.tool.empty() && !model.files.tool.empty())
    w.tool_origin = !scene_tool.empty() ? "robot.tool of the scene file " + scene_file
                                        : "named by the side file " + model.files.side;
  w.world = World(std::move(model), std::move(scene));
  return w;
}

std::string origin_text(const LoadedWorld& w) {
  return w.robot_origin + (w.tool_origin.empty() ? std::string() : "; tool: " + w.tool_origin) +
         (w.payload_origin.empty() ? std::string() : "; payload: " + w.payload_origin);
}

std::string robot_files_text(const RobotModel& r) {
  return "urdf " + r.files.urdf + ", side " + r.files.side + ", srdf " +
         (r.files.srdf.empty() ? std::string("none") : r.files.srdf) +
         (r.files.tool.empty() ? std::string() : ", tool " + r.files.tool) + ", payload " +
         payload_text(r.payload);
}

nlohmann::json world_json(const LoadedWorld& w) {
  const RobotFiles& f = w.robot().files;
  nlohmann::json j = {{"robot",
                       {{"urdf", f.urdf},
                        {"side", f.side},
                        {"srdf", f.srdf.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.srdf)},
                        {"origin", w.robot_origin}}},
                      {"scene", {{"path", w.scene().file}, {"origin", w.scene_origin}}}};
  if (!f.tool.empty()) {  // absent: no tool
    j["robot"]["tool"] = f.tool;
    j["robot"]["tool_origin"] = w.tool_origin;
  }
  const Payload& p = w.robot().payload;
  j["robot"]["payload"] = p.declared() ? nlohmann::json(payload_values(p)) : nlohmann::json(nullptr);
  if (p.declared()) j["robot"]["payload_origin"] = w.payload_origin;
  return j;
}

void TaskArgs::add(CLI::App& app) {
  app.add_option("--tasks", tasks, "task YAML")->capture_default_str();
  app.add_option("--task", task, "task index in the task file")->capture_default_str();
  app.add_option("--start", start, "start joint positions q1,...,qn (rad), instead of --task");
  app.add_option("--goal", goal, "goal joint positions q1,...,qn (rad)");
  app.add_option("--start-velocity", start_velocity, "start joint velocities (rad/s), default 0");
  app.add_option("--goal-velocity", goal_velocity, "goal joint velocities (rad/s), default 0");
  app.add_option("--start-acceleration", start_acceleration,
                 "start joint accelerations (rad/s^2), default 0");
  app.add_option("--goal-acceleration", goal_acceleration, "goal joint accelerations (rad/s^2), default 0");
}

JointVector parse_joint_list(const std::string& text, int dof, const std::string& flag) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(item, &used);
    } catch (...) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size()) throw_input_error("", flag, "'" + item + "' is not a number");
    if (!std::isfinite(x)) throw_input_error("", flag, "'" + item + "' is not finite");
    v.push_back(x);
  }
  if (static_cast<int>(v.size()) != dof)
    throw_input_error(
        "", flag,
        "expected " + std::to_string(dof) + " comma-separated values, got " + std::to_string(v.size()));
  return Eigen::Map<JointVector>(v.data(), dof);
}

Task resolve_task(const TaskArgs& a, const RobotModel& robot) {
  const int n = robot.dof();
  if (a.start.empty() != a.goal.empty())
    throw_input_error("", a.start.empty() ? "--start" : "--goal", "--start and --goal go together");
  Task t;
  if (!a.start.empty()) {
    t.name = "custom";
    t.start_name = "--start";
    t.goal_name = "--goal";
    t.start = BoundaryState::at_rest(parse_joint_list(a.start, n, "--start"));
    t.goal = BoundaryState::at_rest(parse_joint_list(a.goal, n, "--goal"));
    if (!a.start_velocity.empty()) t.start.qd = parse_joint_list(a.start_velocity, n, "--start-velocity");
    if (!a.goal_velocity.empty()) t.goal.qd = parse_joint_list(a.goal_velocity, n, "--goal-velocity");
    if (!a.start_acceleration.empty())
      t.start.qdd = parse_joint_list(a.start_acceleration, n, "--start-acceleration");
    if (!a.goal_acceleration.empty())
      t.goal.qdd = parse_joint_list(a.goal_acceleration, n, "--goal-acceleration");
    check_state(robot, t.start, "", "--start");
    check_state(robot, t.goal, "", "--goal");
    return t;
  }
  TaskSet set = TaskSet::load(a.tasks, robot);
  if (a.task < 0 || a.task >= static_cast<int>(set.tasks.size()))
    throw_input_error(
        a.tasks, "--task",
        std::to_string(a.task) + " is out of range [0, " + std::to_string(set.tasks.size() - 1) + "]");
  t = set.tasks[a.task];
  return t;
}

void check_collision_free(const RobotModel& robot, const Scene& scene, const Task& task) {
  for (int end = 0; end < 2; ++end) {
    const BoundaryState& s = end == 0 ? task.start : task.goal;
    const std::string what = end == 0 ? "start (" + task.start_name + ")" : "goal (" + task.goal_name + ")";
    ClearanceReport r = clearance(robot, scene, s.q.data());
    if (r.min_external < 0.0) {
      const int e = r.min_external_index;
      std::ostringstream os;
      os << "is in collision: " << robot.shapes[robot.external_shapes[e]].name << " (link "
         << robot.shapes[robot.external_shapes[e]].link_name << ") penetrates obstacle '"
         << scene.obstacles[r.external[e].obstacle].name << "' by " << -r.min_external * 1e3 << " mm";
      throw_input_error("", what, os.str());
    }
    if (r.self.pair >= 0 && r.self.distance < 0.0) {
      const auto& [a, b] = robot.self_pairs[r.self.pair];
      std::ostringstream os;
      os << "is in self-collision: " << robot.shapes[a].name << " and " << robot.shapes[b].name
         << " overlap by " << -r.self.distance * 1e3 << " mm";
      throw_input_error("", what, os.str());
    }
  }
}

void ProblemArgs::add(CLI::App& app) {
  app.add_option("--degree", options.degree, "B-spline degree")->capture_default_str();
  app.add_option("-K,--control-points", options.num_control, "control points per joint")
      ->capture_default_str();
  app.add_option("--samples-per-span", options.samples_per_span, "constraint samples per knot span")
      ->capture_default_str();
  app.add_option("--safety-margin", options.safety_margin_m, "required clearance (m)")->capture_default_str();
  app.add_option("--solver-margin", options.solver_clearance_margin_m,
                 "extra clearance the solver aims for (m)")
      ->capture_default_str();
  app.add_option("--limit-scale", options.solver_limit_scale, "solver works against limits times this")
      ->capture_default_str();
  app.add_option("--distance", distance, "distance queries: fast (exact closed forms) or fcl (FCL reference)")
      ->capture_default_str();
  app.add_option("--robust", robust,
                 "payload=LO..HI[,com=R][,inertia=P][,friction=F][,headroom=H]: the torque (and torque-rate) rows "
                 "hold for every plant with a payload of LO..HI kg whose CoM is within R m (default 0.1) of the "
                 "declared one, link masses and inertias within +-P, F N m of friction and a fraction H of each "
                 "torque limit reserved (docs/method.md, Robust plans); default: the nominal plant");
}

ProblemOptions ProblemArgs::resolve() const {
  ProblemOptions o = options;
  o.backend = parse_distance_backend(distance, "--distance");
  if (!robust.empty()) o.robust = parse_robust_spec(robust, "--robust");
  check_problem_options(o);  // here, before any file is read: TrajectoryProblem would find it only later
  return o;
}

std::uint64_t parse_seed(const std::string& text, const std::string& flag) {
  std::uint64_t seed = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, seed);
  if (text.empty() || error != std::errc() || stop != end)
    throw_input_error("", flag,
                      "'" + text + "' is not an integer in [0, " +
                          std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]");
  return seed;
}

Restoration parse_restoration_flag(const std::string& value, Solver resolved, GuessMode guess, bool plain) {
  Restoration r = Restoration::kAuto;
  try {
    r = parse_restoration(value);
  } catch (const InputError&) {
    throw_input_error("", "--restoration", "unknown value '" + value + "' (auto, ipopt or none)");
  }
  if (r == Restoration::kIpopt && !restoration_applies(resolved, guess, plain))
    throw_input_error("", "--restoration",
                      "ipopt acts only where the sqp solves a single guess (--solver sqp --guess paper, not "
                      "--plain); here the solver is " + std::string(solver_name(resolved)) + " with --guess " +
                          (guess == GuessMode::kPaper ? "paper" : "default") + (plain ? " --plain" : ""));
  return r;
}

void SolverArgs::add(CLI::App& app, bool with_guess) {
  app.add_option("--method", method, "gradient strategy: baseline, spdup1, spdup2, spdup3, analytic")
      ->capture_default_str();
  app.add_option("--seed", seed, "random seed, in [0, 2^64 - 1]")->capture_default_str();
  app.add_option("--restarts", options.restarts, "default guess: further attempts when one fails")
      ->capture_default_str();
  app.add_option("--coarse-control", options.coarse_control, kCoarseControlHelp)->capture_default_str();
  app.add_option("--attempt-threads", options.threads,
                 "default guess: attempts run this many at a time (the result does not depend on it)")
      ->capture_default_str();
  app.add_option("--max-evaluations", options.solver.max_evaluations, "SLSQP evaluation cap per attempt")
      ->capture_default_str();
  app.add_option("--time-limit", options.time_limit_s, "time limit of the whole plan, restarts included (s)")
      ->capture_default_str();
  app.add_option("--ftol", options.solver.ftol_rel, "SLSQP relative tolerance on T")->capture_default_str();
  app.add_option("--xtol", options.solver.xtol_rel, "SLSQP relative tolerance on z")->capture_default_str();
  if (with_guess) app.add_option("--guess", guess, "initial guess: default or paper")->capture_default_str();
  app.add_flag(
      "--plain", options.solver.plain,
      "with --guess paper: one plain SLSQP call as the paper ran it (no restarts, re-timing, candidate "
      "choice or re-solves; every row; control points unbounded)");
  app.add_option("--solver", solver,
                 "SQP solver: slsqp (NLopt), sqp (knotspan's structured SQP) or auto (sqp with --guess default, "
                 "slsqp with --guess paper)")
      ->capture_default_str();
  app.add_option("--restoration", restoration, kRestorationHelp)->capture_default_str();
}

PlanOptions SolverArgs::resolve() const {
  PlanOptions o = options;
  o.seed = parse_seed(seed, "--seed");
  o.solver.method = parse_method(method);
  o.guess = parse_guess(guess);
  if (o.solver.plain && o.guess != GuessMode::kPaper)
    throw_input_error("", "--plain", "only with --guess paper (the paper's protocol)");
  o.solver.solver = parse_solver(solver);
  o.restoration = parse_restoration_flag(restoration, resolved_solver(o.solver.solver, o.guess), o.guess,
                                         o.solver.plain);
  check_plan_options(o, kPlanFlagNames);
  return o;
}

std::vector<int> parse_index_list(const std::string& text, int count, const std::string& flag) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  auto num = [&](const std::string& s) {
    std::size_t used = 0;
    int v = -1;
    try {
      v = std::stoi(s, &used);
    } catch (...) {
      used = 0;
    }
    if (s.empty() || used != s.size() || v < 0 || v >= count)
      throw_input_error("", flag, "'" + s + "' is not an index in [0, " + std::to_string(count - 1) + "]");
    return v;
  };
  while (std::getline(ss, item, ',')) {
    auto dash = item.find('-');
    if (dash == std::string::npos) {
      out.push_back(num(item));
    } else {
      int a = num(item.substr(0, dash)), b = num(item.substr(dash + 1));
      if (b < a) throw_input_error("", flag, "range '" + item + "' is reversed");
      for (int i = a; i <= b; ++i) out.push_back(i);
    }
  }
  if (out.empty()) throw_input_error("", flag, "empty list");
  return out;
}

}  // namespace knotspan::cli
