// `knotspan verify` and `knotspan render`: a saved trajectory.json in MuJoCo.
#include <cstdio>
#include <filesystem>

#include "cli_common.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "planner/io/trajectory_io.hpp"
#include "planner/util/errors.hpp"
#include "sim/renderer.hpp"
#include "sim/sim_model.hpp"
#include "sim_bridge.hpp"

namespace knotspan::cli {

namespace {

SplineTrajectory load_for(const std::string& file, const RobotModel& robot) {
  TrajectoryRecord rec = read_trajectory_json(file);
  if (rec.joint_names != robot.joint_names())
    throw_input_error(file, "joint_names",
                      "do not match the robot's joints (" + std::to_string(robot.dof()) + " joints)");
  return rec.trajectory;
}

}  // namespace

void add_sim_commands(CLI::App& root, int& exit_code) {
  struct Args {
    ModelArgs models;
    SimArgs sim;
    std::string trajectory, out;
    bool json = false;
  };
  auto* verify = root.add_subcommand("verify", "execute a saved trajectory.json in MuJoCo and verify it");
  auto va = std::make_shared<Args>();
  va->models.add(*verify);
  va->sim.add(*verify);
  verify->add_option("trajectory", va->trajectory, "trajectory.json written by plan")->required();
  verify->add_option("--out", va->out, "output folder (default: the trajectory's folder)");
  verify->add_flag("--json", va->json, "print the summary as JSON");
  verify->callback([va, &exit_code] {
    World w = load_world(va->models);
    SplineTrajectory t = load_for(va->trajectory, w.robot);
    std::string out =
        va->out.empty() ? std::filesystem::path(va->trajectory).parent_path().string() : va->out;
    if (out.empty()) out = ".";
    SimArgs sim = va->sim;
    sim.no_video = true;
    SimOutcome o = verify_and_render(w.robot, w.scene, t, out, sim);
    if (va->json)
      std::printf("%s\n",
                  nlohmann::json({{"verification", o.summary}, {"outputs", o.outputs}}).dump(2).c_str());
    else {
      std::printf("knotspan verify: %s\n  %s\n", va->trajectory.c_str(), o.headline.c_str());
      for (const auto& f : o.outputs) std::printf("  output           %s\n", f.c_str());
    }
    exit_code = o.passed ? kOk : kFailedVerification;
  });

  auto* render_cmd =
      root.add_subcommand("render", "render a saved trajectory.json to an MP4 (off-screen, OSMesa)");
  auto ra = std::make_shared<Args>();
  ra->models.add(*render_cmd);
  ra->sim.add(*render_cmd);
  render_cmd->add_option("trajectory", ra->trajectory, "trajectory.json written by plan")->required();
  render_cmd->add_option("--out", ra->out, "output folder (default: the trajectory's folder)");
  auto pngs = std::make_shared<bool>(false);
  render_cmd->add_flag("--pngs", *pngs, "also write every frame as PNG");
  render_cmd->callback([ra, pngs, &exit_code] {
    World w = load_world(ra->models);
    SplineTrajectory t = load_for(ra->trajectory, w.robot);
    std::string out =
        ra->out.empty() ? std::filesystem::path(ra->trajectory).parent_path().string() : ra->out;
    if (out.empty()) out = ".";
    SimModel model = SimModel::build(w.robot, w.scene);
    RenderOptions ro;
    ro.out_dir = out;
    ro.width = ra->sim.width;
    ro.height = ra->sim.height;
    ro.fps = ra->sim.fps;
    ro.show_tcp_path = ra->sim.tcp_path;
    ro.write_pngs = *pngs;
    RenderStats rs = render(model, t, ro);
    std::printf("knotspan render: %d frames %dx%d in %.2f s (%.1f frames/s)\n  output           %s\n",
                rs.frames, rs.width, rs.height, rs.wall_time, rs.frames_per_second, rs.video_path.c_str());
    exit_code = kOk;
  });
}

}  // namespace knotspan::cli
