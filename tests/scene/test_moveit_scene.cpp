// MoveIt planning scenes (planner/scene/moveit_scene.hpp) read as scenes: a file written to the message
// definitions gives each shape where its object pose, shape pose and frame put it (values worked by hand
// below), and the kitchen written as a planning scene is the kitchen scene.
#include <gtest/gtest.h>

#include "planner/scene/moveit_scene.hpp"
#include "support/kitchen.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

const Obstacle& named(const Scene& s, const std::string& name) {
  const int i = s.obstacle_index(name);
  EXPECT_GE(i, 0) << name;
  return s.obstacles.at(static_cast<std::size_t>(std::max(i, 0)));
}

TEST(MoveItScene, EachShapeIsAtItsObjectPoseTimesItsShapePoseInItsFrame) {
  const std::string file = test::source_path("tests/data/moveit/shapes_scene.yaml");
  ASSERT_TRUE(is_moveit_planning_scene(file));
  const Scene s = Scene::load(file);
  EXPECT_EQ(s.name, "shapes");
  ASSERT_EQ(s.obstacles.size(), 4u);
  EXPECT_LT((s.base_pose.translation() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-15);
  // The table object: a quarter turn about z at (1, 0, 0); MoveIt's x, y, z, w order, normalised.
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Obstacle& box = named(s, "table/0");
  ASSERT_EQ(box.kind, ObstacleKind::kBox);
  EXPECT_LT((box.box.center - Eigen::Vector3d(1.0, 0.5, 0.0)).norm(), 1e-12);  // +0.5 along the object's x = world y
  EXPECT_LT((box.box.half_extents - Eigen::Vector3d(1.0, 0.5, 0.05)).norm(), 1e-15);
  EXPECT_LT((box.box.rotation - rz).norm(), 1e-12);
  const Obstacle& cyl = named(s, "table/1");
  ASSERT_EQ(cyl.kind, ObstacleKind::kCylinder);
  EXPECT_LT((cyl.cylinder.center - Eigen::Vector3d(1.0, 0.0, 0.5)).norm(), 1e-12);
  // its z turned about x becomes the object's -y, which the object's quarter turn about z makes world +x
  EXPECT_LT((cyl.cylinder.axis - Eigen::Vector3d(1.0, 0.0, 0.0)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(cyl.cylinder.half_length, 0.2);
  EXPECT_DOUBLE_EQ(cyl.cylinder.radius, 0.1);
  const Obstacle& ball = named(s, "table/2");
  ASSERT_EQ(ball.kind, ObstacleKind::kSphere);
  EXPECT_LT((ball.sphere.center - Eigen::Vector3d(0.0, 0.0, 0.0)).norm(), 1e-12);  // +1 along the object's y
  EXPECT_DOUBLE_EQ(ball.sphere.radius, 0.2);
  // The mesh in the frame `shelf`, 1 m above the planning frame.
  const Obstacle& tetra = named(s, "tetra");
  ASSERT_EQ(tetra.kind, ObstacleKind::kMesh);
  ASSERT_EQ(tetra.mesh.triangles.size(), 4u);
  for (const Eigen::Vector3d& v : tetra.mesh.vertices) EXPECT_GE(v.z(), 1.0 - 1e-15);
  EXPECT_LT(point_mesh_distance(Eigen::Vector3d(0.02, 0.02, 1.02), tetra.mesh), 0.0);  // inside
}

TEST(MoveItScene, TheKitchenWrittenAsAPlanningSceneIsTheKitchen) {
  // scenes/moveit/kitchen_planning_scene.yaml is scripts/scene-to-moveit.py's output for scenes/kitchen.yaml.
  const Scene& k = test::kitchen().scene;
  const Scene m = Scene::load(test::source_path("scenes/moveit/kitchen_planning_scene.yaml"));
  EXPECT_LT((m.base_pose.matrix() - k.base_pose.matrix()).norm(), 1e-12);
  ASSERT_EQ(m.obstacles.size(), k.obstacles.size());
  for (const Obstacle& o : k.obstacles) {
    const Obstacle& p = named(m, o.name);
    ASSERT_EQ(p.kind, o.kind) << o.name;
    EXPECT_LT((p.box.center - o.box.center).norm(), 1e-12) << o.name;
    EXPECT_LT((p.box.half_extents - o.box.half_extents).norm(), 1e-12) << o.name;
    EXPECT_LT((p.box.rotation - o.box.rotation).norm(), 1e-12) << o.name;
  }
}

TEST(MoveItScene, AKnotspanSceneIsNotOne) {
  EXPECT_FALSE(is_moveit_planning_scene(test::source_path("scenes/kitchen.yaml")));
  EXPECT_FALSE(is_moveit_planning_scene(test::source_path("tests/data/moveit/no_such_file.yaml")));
}

}  // namespace
}  // namespace knotspan
