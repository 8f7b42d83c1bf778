// A scene's recorded hash covers the mesh files it names, so verify/render notice an edited mesh; scenes
// without meshes keep the plain file hash that older trajectory records hold.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "planner/io/model_provenance.hpp"
#include "planner/util/content_hash.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

TEST(SceneHash, CoversMeshFilesAndKeepsThePlainHashWithoutThem) {
  const std::string kitchen = test::source_path("scenes/kitchen.yaml");
  EXPECT_EQ(scene_content_hash(kitchen), file_content_hash(kitchen));

  const std::string dir = test::temp_dir("scene_hash");
  std::filesystem::copy_file(test::source_path("scenes/meshes/cube.obj"), dir + "/cube.obj");
  const std::string scene = dir + "/s.yaml";
  std::ofstream(scene) << "obstacles:\n  - {name: m, type: mesh, file: cube.obj, scale: 0.1}\n";
  const std::string before = scene_content_hash(scene);
  EXPECT_EQ(before, file_content_hash(scene) + "+" + file_content_hash(dir + "/cube.obj"));
  std::ofstream(dir + "/cube.obj", std::ios::app) << "# edited\n";
  EXPECT_NE(scene_content_hash(scene), before);
  // A mesh that is gone: the scene no longer loads, and its hash is the YAML's alone (not the record's).
  std::filesystem::remove(dir + "/cube.obj");
  EXPECT_EQ(scene_content_hash(scene), file_content_hash(scene));
}

}  // namespace
}  // namespace knotspan
