#pragma once
// Running the real `knotspan` executable from tests, and copies of the model files to edit.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/test_paths.hpp"

namespace knotspan::test {

struct CliResult {
  int code = -1;
  std::string out;  // stdout + stderr
};

inline CliResult run_knotspan(const std::string& args) {
  const std::string cmd =
      "cd " + temp_dir("cli_cwd") + " && " + binary_path("apps/knotspan") + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  CliResult r;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Replaces the first `from` in the file by `to`; fails the test when `from` is absent.
inline void edit_file(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = read_text(path);
  const auto pos = text.find(from);
  if (pos == std::string::npos) throw std::runtime_error("'" + from + "' not in " + path);
  text.replace(pos, from.size(), to);
  std::ofstream(path) << text;
}

// A fresh folder holding copies of the UR5e's URDF, side file and SRDF (ur5e.*) and of the kitchen files.
inline std::string model_copies(const std::string& tag) {
  const std::string dir = temp_dir(tag);
  for (const char* f : {"models/ur5e.urdf", "models/ur5e.srdf", "models/ur5e.collision.yaml",
                        "scenes/kitchen.yaml", "scenes/kitchen_tasks.yaml"})
    std::filesystem::copy_file(source_path(f), dir + "/" + std::filesystem::path(f).filename().string());
  return dir;
}

inline nlohmann::json read_json(const std::string& path) {
  nlohmann::json j;
  std::ifstream(path) >> j;
  return j;
}

}  // namespace knotspan::test
