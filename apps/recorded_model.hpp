#pragma once
// `verify` and `render` of a trajectory.json run on the robot and scene it was planned with: the files it
// records, checked against their content hashes. A robot or scene given on the command line must be the
// same model (joint names, limits and file hashes); --force-model runs on it anyway and says so.
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "planner/io/trajectory_io.hpp"

namespace knotspan::cli {

struct RecordedWorld {
  LoadedWorld world;
  std::vector<std::string> notes;  // how the model was chosen; "forced model: ..." lines when forced
  bool forced = false;
};

// Throws InputError (naming the file, flag and what differs) unless `force_model`.
RecordedWorld world_for_trajectory(const std::string& trajectory_file, const TrajectoryRecord& record,
                                   const ModelArgs& args, bool force_model);

}  // namespace knotspan::cli
