#pragma once
// The commands' view of the simulator: execute + verify a trajectory, render it, and say what came out.
#include <CLI/CLI.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/io/output_folder.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"
#include "planner/spline/joint_trajectory.hpp"
#include "sim/renderer.hpp"
#include "sim/run_page.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"

namespace knotspan::cli {

struct SimArgs {
  bool no_video = false, no_plot = false;
  // Verifier bounds; limit_tolerance NaN = not given: 1e-3 for knotspan's plans, 1e-6 for foreign ones.
  VerifyOptions verify;
  double limit_tolerance = std::numeric_limits<double>::quiet_NaN();
  double timestep_s = 0.001;
  int width = 800, height = 450;
  double fps = 30.0;
  bool tcp_path = true;
  void add(CLI::App& app);
  // The options the verifier runs with; `foreign`: a trajectory knotspan did not plan. Throws InputError.
  VerifyOptions resolve(bool foreign) const;
  // Every flag of the group against its bounds (those of VerifyOptions, SimOptions and RenderOptions, named
  // as flags), and the programs the outputs need (ffmpeg unless --no-video for a command that renders,
  // gnuplot unless --no-plot for one that plots): InputError, before any file is read.
  void check(bool foreign, bool renders, bool plots) const;
  RenderOptions render_options() const;
};

struct SimOutcome {
  bool passed = false;
  std::string headline;  // one line: verdict and the first violation
  nlohmann::json summary;
  std::vector<std::string> outputs;
};

// Builds the sim model (SimError -> InputError naming the robot: a model MuJoCo cannot build is bad input).
SimModel build_sim_model(const World& world, const SimArgs& args);

// Executes and verifies, then stages in `folder` model.xml, verify.csv, verify.png (unless --no-plot),
// report.html (the run as a page, sim/run_page.hpp, with `facts` in its header), the verdict verify.json and
// the video (unless --no-video), for the caller to commit. `notes` go into verify.json and the summary;
// `outputs` are the final paths. `judged` is the file `traj` was read from (or was staged as), named in
// verify.json.
SimOutcome verify_and_render(const SimModel& model, const JointTrajectory& traj, const RecordedFile& judged,
                             OutputFolder& folder, const SimArgs& args, const RunFacts& facts,
                             bool foreign = false, const std::vector<std::string>& notes = {});

}  // namespace knotspan::cli
