// Occupancy obstacles in scene files: one point set written as PLY (ascii, both binary byte orders), PCD (ascii,
// binary) and an OctoMap .bt gives the same voxels; the loaded map agrees with FCL's octree of the points to
// 1e-6 m; the pose is applied; the scene hash covers the map file; every bad input is a named InputError.
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "planner/geometry/distance.hpp"
#include "planner/io/model_provenance.hpp"
#include "planner/scene/scene.hpp"
#include "planner/util/errors.hpp"
#include "planner/world/clearance.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

constexpr double kVoxel = 0.04;

// A scanned-looking set: a noisy plane patch and a ball's surface, plus one NaN point (a missing return).
std::vector<Eigen::Vector3f> cloud_points() {
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.003f);
  std::vector<Eigen::Vector3f> p;
  for (float x = -0.5f; x < 0.5f; x += 0.011f)
    for (float y = -0.3f; y < 0.4f; y += 0.011f) p.emplace_back(x, y, 0.1f + noise(rng));
  for (int i = 0; i < 2000; ++i) {
    Eigen::Vector3f d(noise(rng), noise(rng), noise(rng));
    p.push_back(Eigen::Vector3f(0.2f, 0.1f, 0.35f) + 0.15f * d.normalized());
  }
  p.emplace_back(NAN, 0.0f, 0.0f);
  return p;
}

void put(std::ofstream& out, float v, bool big) {
  char b[4];
  std::memcpy(b, &v, 4);
  if (big) std::reverse(b, b + 4);
  out.write(b, 4);
}

class OccupancyScene : public ::testing::Test {
 protected:
  void SetUp() override { dir = test::temp_dir("occupancy_scene"); }
  std::string path(const std::string& name) const { return dir + "/" + name; }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  std::string write_ply(const std::string& name, const std::string& format) const {
    const auto pts = cloud_points();
    std::ofstream out(path(name), std::ios::binary);
    // An element before the vertices and an extra property, which the reader must step over.
    out << "ply\nformat " << format << " 1.0\ncomment test\nelement camera 1\nproperty float fx\n"
        << "element vertex " << pts.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "property uchar red\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n";
    const bool ascii = format == "ascii", big = format == "binary_big_endian";
    if (ascii) out << "500\n"; else put(out, 500.0f, big);
    for (const auto& p : pts) {
      if (ascii) {
        out << p.x() << " " << p.y() << " " << p.z() << " 7\n";
      } else {
        for (int k = 0; k < 3; ++k) put(out, p[k], big);
        out.put(7);
      }
    }
    return path(name);
  }
  std::string write_pcd(const std::string& name, bool binary) const {
    const auto pts = cloud_points();
    std::ofstream out(path(name), std::ios::binary);
    out << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 8\nTYPE F F F F\nCOUNT 1 1 1 1\n"
        << "WIDTH " << pts.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << pts.size() << "\nDATA "
        << (binary ? "binary" : "ascii") << "\n";
    for (const auto& p : pts) {
      if (binary) {
        for (int k = 0; k < 3; ++k) put(out, p[k], false);
        const double intensity = 0.5;
        out.write(reinterpret_cast<const char*>(&intensity), 8);
      } else {
        out << p.x() << " " << p.y() << " " << p.z() << " 0.5\n";
      }
    }
    return path(name);
  }
  std::shared_ptr<octomap::OcTree> octree_of_points() const {
    auto tree = std::make_shared<octomap::OcTree>(kVoxel);
    for (const auto& p : cloud_points())
      if (p.allFinite()) tree->updateNode(octomap::point3d(p.x(), p.y(), p.z()), true);
    return tree;
  }
  Scene scene_with(const std::string& entry) const {
    return Scene::load(write("s.yaml", "obstacles:\n  - {name: scan, type: occupancy, " + entry + "}\n"));
  }
  template <typename F>
  void expect_error(F load, const std::string& part1, const std::string& part2) const {
    try {
      load();
      ADD_FAILURE() << "no error (" << part1 << ", " << part2 << ")";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part1), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part2), std::string::npos) << e.what();
    }
  }
  std::string dir;
};

bool same_boxes(const VoxelMap& a, const VoxelMap& b) {
  if (a.boxes.size() != b.boxes.size() || a.voxel_count != b.voxel_count) return false;
  for (std::size_t i = 0; i < a.boxes.size(); ++i)
    if (a.boxes[i].lo != b.boxes[i].lo || a.boxes[i].size != b.boxes[i].size) return false;
  return true;
}

TEST_F(OccupancyScene, EveryFormatGivesTheSameVoxels) {
  const std::string v = ", voxel_size: " + std::to_string(kVoxel);
  const Scene ref = scene_with("file: " + write_ply("a.ply", "ascii") + v);
  ASSERT_EQ(ref.obstacles.size(), 1u);
  const Obstacle& o = ref.obstacles[0];
  EXPECT_EQ(o.kind, ObstacleKind::kOccupancy);
  EXPECT_STREQ(kind_name(o.kind), "occupancy");
  EXPECT_GT(o.voxels.voxel_count, 300u);
  EXPECT_LT(o.voxels.boxes.size(), o.voxels.voxel_count);
  for (const std::string& f : {write_ply("le.ply", "binary_little_endian"), write_ply("be.ply", "binary_big_endian"),
                               write_pcd("a.pcd", false), write_pcd("b.pcd", true)})
    EXPECT_TRUE(same_boxes(o.voxels, scene_with("file: " + f + v).obstacles[0].voxels)) << f;
  ASSERT_TRUE(octree_of_points()->writeBinary(path("m.bt")));
  const Scene bt = scene_with("file: m.bt");
  EXPECT_TRUE(same_boxes(o.voxels, bt.obstacles[0].voxels));
  EXPECT_DOUBLE_EQ(bt.obstacles[0].voxels.resolution, kVoxel);
}

TEST_F(OccupancyScene, LoadedMapAgreesWithFclOctreeOfThePoints) {
  const Scene s = scene_with("file: " + write_ply("a.ply", "binary_little_endian") + ", voxel_size: " +
                             std::to_string(kVoxel));
  const Obstacle& o = s.obstacles[0];
  const std::shared_ptr<const octomap::OcTree> points_tree = octree_of_points();
  fcl::OcTreed reference(points_tree);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.7, 0.7), r(0.01, 0.08);
  int separated = 0;
  double worst = 0.0;
  for (int i = 0; i < 600; ++i) {
    Capsule c;
    c.a = Eigen::Vector3d(u(rng), u(rng), u(rng) * 0.5 + 0.2);
    c.b = c.a + 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.radius = r(rng);
    const double d = obstacle_distance(c, o);
    if (d < 1e-6) continue;
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translation() = 0.5 * (c.a + c.b);
    pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (c.b - c.a).normalized())
                        .toRotationMatrix();
    fcl::Capsuled cap(c.radius, (c.b - c.a).norm());
    fcl::DistanceRequestd request;
    request.gjk_solver_type = fcl::GST_INDEP;
    request.distance_tolerance = 1e-12;
    fcl::DistanceResultd result;
    fcl::distance(&reference, fcl::Transform3d::Identity(), &cap, pose, request, result);
    worst = std::max(worst, std::abs(d - result.min_distance));
    ++separated;
  }
  EXPECT_GT(separated, 300);
  EXPECT_LT(worst, 1e-6);
  std::cout << "[ fcl      ] loaded cloud: " << separated << " separated capsules, max |ours - fcl octree| = " << worst
            << " m\n";
}

TEST_F(OccupancyScene, PoseMovesTheMap) {
  const std::string f = write_ply("a.ply", "ascii");
  const Scene plain = scene_with("file: " + f + ", voxel_size: 0.04");
  const Scene posed = scene_with("file: " + f + ", voxel_size: 0.04, position: [1, 2, 3], rotation: {quaternion: "
                                 "[0.9238795, 0, 0, 0.3826834]}");
  const Eigen::Matrix3d r = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Capsule c{Eigen::Vector3d(0.1, 0.0, 0.3), Eigen::Vector3d(0.3, 0.2, 0.5), 0.02};
  Capsule moved{r * c.a + Eigen::Vector3d(1, 2, 3), r * c.b + Eigen::Vector3d(1, 2, 3), 0.02};
  EXPECT_NEAR(obstacle_distance(c, plain.obstacles[0]), obstacle_distance(moved, posed.obstacles[0]), 1e-6);
  // The broad-phase bound is a lower bound here too.
  const Obstacle& o = posed.obstacles[0];
  EXPECT_LE(obstacle_lower_bound(o, 0.5 * (moved.a + moved.b), 0.5 * (moved.b - moved.a).norm() + moved.radius),
            obstacle_distance(moved, o));
}

TEST_F(OccupancyScene, SceneHashCoversTheMapFile) {
  write_ply("a.ply", "ascii");
  const std::string s = write("h.yaml", "obstacles:\n  - {name: scan, type: occupancy, file: a.ply, voxel_size: 0.04}\n");
  const std::string before = scene_content_hash(s);
  std::ofstream(path("a.ply"), std::ios::app) << "\n";
  EXPECT_NE(scene_content_hash(s), before);
}

TEST_F(OccupancyScene, BadInputIsANamedInputError) {
  const std::string ply = write_ply("a.ply", "ascii");
  expect_error([&] { scene_with("file: nope.ply, voxel_size: 0.02"); }, "obstacles[0].file", "does not exist");
  expect_error([&] { scene_with("file: " + ply); }, "obstacles[0].voxel_size", "required");
  expect_error([&] { scene_with("file: " + ply + ", voxel_size: 0"); }, "obstacles[0].voxel_size", "positive");
  expect_error([&] { scene_with("file: " + ply + ", voxel_size: -0.1"); }, "obstacles[0].voxel_size", "positive");
  expect_error([&] { scene_with("file: " + write("x.xyz", "0 0 0\n") + ", voxel_size: 0.1"); }, "x.xyz",
               "unknown extension");
  expect_error([&] { scene_with("file: " + write("h.ply", "PLY\nformat ascii 1.0\nend_header\n") + ", voxel_size: 0.1"); },
               "h.ply", "is not a PLY file");
  expect_error([&] {
    scene_with("file: " + write("f.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n") + ", voxel_size: 0.1");
  }, "f.ply", "binary_middle_endian");
  expect_error([&] {
    scene_with("file: " + write("nz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                          "end_header\n0 0\n") + ", voxel_size: 0.1");
  }, "nz.ply", "no scalar vertex property z");
  expect_error([&] {
    scene_with("file: " + write("short.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                             "property float y\nproperty float z\nend_header\n0 0 0\n") +
               ", voxel_size: 0.1");
  }, "short.ply", "ends before its last point");
  expect_error([&] {
    scene_with("file: " + write("e.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                                         "property float y\nproperty float z\nend_header\n") + ", voxel_size: 0.1");
  }, "e.ply", "holds no point");
  expect_error([&] {
    scene_with("file: " + write("nan.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n"
                                           "nan nan nan\n") + ", voxel_size: 0.1");
  }, "nan.pcd", "holds no point");
  expect_error([&] {
    scene_with("file: " + write("c.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\n"
                                         "DATA binary_compressed\n") + ", voxel_size: 0.1");
  }, "c.pcd", "binary_compressed");
  expect_error([&] { scene_with("file: " + write("nd.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n") + ", voxel_size: 0.1"); },
               "nd.pcd", "no DATA line");
  expect_error([&] { scene_with("file: " + write("far.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA ascii\n"
                                                             "5000 0 0\n") + ", voxel_size: 0.1"); },
               "far.pcd", "outside OctoMap's grid");
  expect_error([&] { scene_with("file: " + write("bad.bt", "# not an octomap\n")); }, "bad.bt",
               "is not an OctoMap binary tree");
  ASSERT_TRUE(octree_of_points()->writeBinary(path("m.bt")));
  expect_error([&] { scene_with("file: m.bt, voxel_size: 0.05"); }, "obstacles[0].voxel_size", ".bt has its own");
  expect_error([&] { scene_with("voxel_size: 0.05"); }, "obstacles[0]", "file");
}

}  // namespace
}  // namespace knotspan
