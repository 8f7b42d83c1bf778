#pragma once
#include <string>

namespace knotspan::test {
// Absolute path of a file in the source tree, e.g. source_path("models/ur5e.urdf").
std::string source_path(const std::string& relative);
// Absolute path of a file in the build tree, e.g. binary_path("apps/knotspan").
std::string binary_path(const std::string& relative);
// A fresh empty temporary directory (unique per call), removed at exit when every test of the binary passed.
std::string temp_dir(const std::string& tag);
}  // namespace knotspan::test
