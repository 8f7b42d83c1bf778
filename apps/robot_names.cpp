#include "robot_names.hpp"

#include <algorithm>
#include <filesystem>

#include "cli_common.hpp"
#include "planner/util/errors.hpp"

namespace knotspan::cli {
namespace fs = std::filesystem;

std::vector<std::string> shipped_robot_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(default_path("models"), ec))
    if (entry.is_regular_file() && entry.path().extension() == ".urdf")
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve_robot_name(const std::string& robot) {
  const bool is_path = robot.find('/') != std::string::npos ||
                       (robot.size() >= 5 && robot.compare(robot.size() - 5, 5, ".urdf") == 0);
  if (is_path || robot.empty()) return robot;
  const std::vector<std::string> names = shipped_robot_names();
  if (std::find(names.begin(), names.end(), robot) != names.end())
    return default_path("models/" + robot + ".urdf");
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw_input_error("", "--robot",
                    "unknown robot '" + robot + "' (shipped: " + list + "; or give the path of a URDF)");
}

}  // namespace knotspan::cli
