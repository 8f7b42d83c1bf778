#pragma once
// `--robot ur10e`: short names for the robots shipped in models/.
#include <string>
#include <vector>

namespace knotspan::cli {

// The shipped robots: the stems of models/*.urdf in the source tree, sorted.
std::vector<std::string> shipped_robot_names();

// A bare name (no '/' and not ending in ".urdf") is a shipped robot: returns models/<name>.urdf, or throws
// InputError naming --robot and listing the shipped names. Anything else is a path and is returned unchanged.
std::string resolve_robot_name(const std::string& robot);

}  // namespace knotspan::cli
