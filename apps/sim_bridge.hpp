#pragma once
// The commands' view of the simulator: execute + verify a trajectory, render it, and say what came out.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"
#include "planner/spline/trajectory.hpp"

namespace knotspan::cli {

struct SimArgs {
  bool no_video = false;
  double timestep_s = 0.001;
  int width = 800, height = 450;
  double fps = 30.0;
  bool tcp_path = true;
  void add(CLI::App& app);
};

struct SimOutcome {
  bool passed = false;
  std::string headline;  // one line: verdict and the first violation
  nlohmann::json summary;
  std::vector<std::string> outputs;
};

SimOutcome verify_and_render(const RobotModel& robot, const Scene& scene, const SplineTrajectory& traj,
                             const std::string& out_dir, const SimArgs& args);

}  // namespace knotspan::cli
