#pragma once
// The human summary and the JSON summary of a plan (and, when run, its verification).
#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.hpp"

namespace knotspan::cli {

struct RunReport {
  std::string command, task_label, method, out_dir;
  const Plan* plan = nullptr;
  const LoadedWorld* world = nullptr;  // the robot and scene files planned with
  std::vector<std::string> outputs;
  nlohmann::json verification;  // null when not verified
  std::string verification_summary;
};

nlohmann::json plan_json(const Plan& plan);
void print_human(const RunReport& r);
void print_json(const RunReport& r);

}  // namespace knotspan::cli
