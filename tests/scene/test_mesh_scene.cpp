// Mesh obstacles in scene files: the shipped cube as STL and OBJ (scale, pose, path beside the scene), the
// broad-phase bound, and a named error for each bad mesh input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "planner/geometry/distance.hpp"
#include "planner/world/clearance.hpp"
#include "planner/scene/scene.hpp"
#include "planner/util/errors.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

// A mesh of a box against the box itself: equal while the segment is outside; with the segment inside, the
// mesh's deepest-point depth and the box's least separating translation, which is never less.
void expect_box_distance(double mesh, double box, const Capsule& c) {
  if (mesh > -c.radius) {
    EXPECT_NEAR(mesh, box, 1e-12);
  } else {
    EXPECT_LE(box, mesh + 1e-12);
  }
}


class MeshScene : public ::testing::Test {
 protected:
  // Scene files in a temporary folder, next to a copy of the shipped meshes in meshes/.
  void SetUp() override {
    dir = test::temp_dir("mesh_scene");
    std::filesystem::create_directories(dir + "/meshes");
    for (const char* m : {"cube.stl", "cube.obj"})
      std::filesystem::copy_file(std::string(KNOTSPAN_SOURCE_DIR) + "/scenes/meshes/" + m,
                                 dir + "/meshes/" + m, std::filesystem::copy_options::overwrite_existing);
  }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
  }
  std::string dir;
  template <typename F>
  void expect_error(F load, const std::string& part1, const std::string& part2) {
    try {
      load();
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part1), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part2), std::string::npos) << e.what();
    }
  }
};

TEST_F(MeshScene, StlAndObjCubesBecomeTheScaledPosedBox) {
  const std::string f =
      write("m.yaml",
            "obstacles:\n"
            "  - {name: a, type: mesh, file: meshes/cube.stl, scale: [0.2, 0.4, 0.6], center: [1, 2, 3]}\n"
            "  - {name: b, type: mesh, file: meshes/cube.obj, scale: 0.5, center: [0, 0, 1],\n"
            "     rotation: [[0, -1, 0], [1, 0, 0], [0, 0, 1]]}\n");
  const Scene s = Scene::load(f);
  ASSERT_EQ(s.obstacles.size(), 2u);
  for (const Obstacle& o : s.obstacles) {
    EXPECT_EQ(o.kind, ObstacleKind::kMesh);
    EXPECT_EQ(std::string(kind_name(o.kind)), "mesh");
    EXPECT_EQ(o.mesh.vertices.size(), 8u);  // the STL's 36 corners welded
    EXPECT_EQ(o.mesh.triangles.size(), 12u);
  }
  EXPECT_TRUE(std::filesystem::equivalent(s.obstacles[0].mesh_file,
                                          std::filesystem::path(f).parent_path() / "meshes/cube.stl"));
  const Box a{{1, 2, 3}, Eigen::Matrix3d::Identity(), {0.1, 0.2, 0.3}};
  EXPECT_LT((s.obstacles[0].mesh.bounds.center - a.center).norm(), 1e-15);
  EXPECT_LT((s.obstacles[0].mesh.bounds.half_extents - a.half_extents).norm(), 1e-15);
  Box b{{0, 0, 1}, Eigen::Matrix3d::Identity(), {0.25, 0.25, 0.25}};
  b.rotation << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  // Same distances as the boxes they describe, and a broad-phase bound below them.
  for (const Capsule& c :
       {Capsule{{1.5, 2, 3}, {1.5, 2.5, 3}, 0.05}, Capsule{{1, 2, 2}, {1, 2, 4}, 0.01},
        Capsule{{0, 0, 0}, {0.1, 0, 1}, 0.02}, Capsule{{-1, 0.5, 1.2}, {1, 0.5, 1.2}, 0.2}}) {
    expect_box_distance(obstacle_distance(c, s.obstacles[0], DistanceBackend::kFast), distance_value(c, a), c);
    expect_box_distance(obstacle_distance(c, s.obstacles[1], DistanceBackend::kFast), distance_value(c, b), c);
    for (const Obstacle& o : s.obstacles) {
      const Eigen::Vector3d centre = 0.5 * (c.a + c.b);
      const double reach = 0.5 * (c.b - c.a).norm() + c.radius;
      EXPECT_LE(obstacle_lower_bound(o, centre, reach),
                obstacle_distance(c, o, DistanceBackend::kFast) + 1e-12);
    }
  }
}

TEST_F(MeshScene, BadMeshInputIsNamed) {
  auto scene = [&](const std::string& body) {
    return write("m.yaml", "obstacles:\n  - {name: m, type: mesh, " + body + "}\n");
  };
  expect_error([&] { Scene::load(scene("file: meshes/none.stl")); }, "obstacles[0].file", "does not exist");
  expect_error([&] { Scene::load(scene("file: meshes/cube.ply")); }, "obstacles[0].file",
               "unknown extension");
  expect_error([&] { Scene::load(scene("scale: 1")); }, "obstacles[0]", "file");
  expect_error([&] { Scene::load(scene("file: meshes/cube.stl, scale: 0")); }, "obstacles[0].scale", "zero");
  std::ofstream(dir + "/meshes/empty.obj") << "# nothing\n";
  expect_error([&] { Scene::load(scene("file: meshes/empty.obj")); }, "obstacles[0].file", "empty.obj");
  std::ofstream(dir + "/meshes/garbage.stl") << "solid x\n  facet normal 0 0 1\n    outer lop\n";
  expect_error([&] { Scene::load(scene("file: meshes/garbage.stl")); }, "obstacles[0].file", "garbage.stl");
  // One triangle: read fine, but not a closed surface.
  std::ofstream(dir + "/meshes/open.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  expect_error([&] { Scene::load(scene("file: meshes/open.obj")); }, "open.obj", "not a closed surface");
}

}  // namespace
}  // namespace knotspan

namespace knotspan {
namespace {

// The shipped mesh kitchen is the box kitchen: the same distances wherever a capsule's segment is outside;
// with it inside, a mesh reports the deepest point's depth and a box the least separating translation, which
// is never less.
TEST(MeshKitchen, HasTheBoxKitchensDistances) {
  const Scene boxes = Scene::load(std::string(KNOTSPAN_SOURCE_DIR) + "/scenes/kitchen.yaml");
  const Scene meshes = Scene::load(std::string(KNOTSPAN_SOURCE_DIR) + "/scenes/kitchen_mesh.yaml");
  ASSERT_EQ(meshes.obstacles.size(), boxes.obstacles.size());
  EXPECT_LT((meshes.base_pose.matrix() - boxes.base_pose.matrix()).norm(), 1e-15);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng) + 0.5),
        b = a + 0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Capsule c{a, b, 0.05};
    for (std::size_t k = 0; k < boxes.obstacles.size(); ++k) {
      ASSERT_EQ(meshes.obstacles[k].name, boxes.obstacles[k].name);
      const double mesh = obstacle_distance(c, meshes.obstacles[k]), box = obstacle_distance(c, boxes.obstacles[k]);
      if (mesh > -c.radius) {
        worst = std::max(worst, std::abs(mesh - box));
      } else {
        EXPECT_LE(box, mesh + 1e-12) << boxes.obstacles[k].name;
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace knotspan
