// MuJoCo's contact distance against the exact one, per pair of shape kinds the sim model can hold (robot
// capsule or box against scene sphere, capsule, box, cylinder or mesh, and the self pairs), with the contact
// margin the sim model gives that pair. The rule (sim/mjcf_builder.hpp): the near-miss margin only where MuJoCo
// 2.2's distance is exact, margin 0 elsewhere, so that MuJoCo never reports a penetration between shapes that
// are apart. Measured here on random poses at exact gaps of 0.1-2 mm (the exact distance is the planner's,
// planner/geometry/distance.hpp): with the old 5 mm margin on every pair, capsule-cylinder contacts came up to
// 5.6 mm early, capsule-mesh 3.0 mm, box-mesh 3.3 mm, box-cylinder 2.3 mm, box-box 1.0 mm, and a contact at
// distance < 0 was reported for ~10 % of the capsule-cylinder and capsule-mesh poses (gaps up to 1.5 mm).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>
#include <memory>
#include <random>

#include "planner/geometry/distance.hpp"
#include "planner/geometry/mesh.hpp"
#include "sim/mjcf_builder.hpp"
#include "sim/mjcf_import.hpp"
#include "sim/sim_model.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

using Eigen::Vector3d;

std::string vec(const Vector3d& v) {
  return format_number(v.x()) + " " + format_number(v.y()) + " " + format_number(v.z());
}
std::string quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return format_number(q.w()) + " " + format_number(q.x()) + " " + format_number(q.y()) + " " +
         format_number(q.z());
}

// The scene side of a pair: one obstacle kind, at the origin.
enum class SceneKind { kSphere, kCapsule, kBox, kCylinder, kMesh };
const char* name(SceneKind k) {
  static const char* names[] = {"sphere", "capsule", "box", "cylinder", "mesh"};
  return names[static_cast<int>(k)];
}

// One random pair: the robot shape (capsule or box) at an exact gap from the scene shape, both as the planner
// sees them and as MJCF geoms `a` (on a free body: MuJoCo skips pairs of two static geoms) and `b`.
struct Pose {
  double exact = 0.0;
  std::string asset, geom_a, geom_b;
};

class PairSampler {
 public:
  explicit PairSampler(unsigned seed) : rng_(seed) {}

  Pose sample(bool robot_box, SceneKind kind, double gap) {
    Box box;
    box.rotation = rotation();
    box.half_extents = Vector3d(uniform(0.02, 0.22), uniform(0.02, 0.22), uniform(0.02, 0.22));
    Cylinder cyl;
    cyl.axis = rotation().col(2);
    cyl.radius = uniform(0.02, 0.12);
    cyl.half_length = uniform(0.03, 0.23);
    Capsule cap;
    const Vector3d axis = rotation().col(0);
    const double half = uniform(0.0, 0.2);
    cap.a = -half * axis;
    cap.b = half * axis;
    cap.radius = uniform(0.02, 0.12);
    const Sphere sphere{Vector3d::Zero(), cap.radius};
    const Mesh mesh = box_mesh(box);
    const Vector3d dir = Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)).normalized();
    const Eigen::Matrix3d r = rotation();
    const double a_half = uniform(0.0, 0.15), a_radius = uniform(0.02, 0.08);
    const Vector3d a_box(uniform(0.01, 0.11), uniform(0.01, 0.11), uniform(0.01, 0.11));
    auto capsule_at = [&](double s) {
      return Capsule{s * dir - a_half * r.col(2), s * dir + a_half * r.col(2), a_radius};
    };
    auto box_at = [&](double s) {
      Box b;
      b.center = s * dir;
      b.rotation = r;
      b.half_extents = a_box;
      return b;
    };
    auto exact_at = [&](double s) {
      if (!robot_box) {
        const Capsule c = capsule_at(s);
        switch (kind) {
          case SceneKind::kSphere: return distance_value(c, sphere);
          case SceneKind::kCapsule: return distance_value(c, cap);
          case SceneKind::kBox: return distance_value(c, box);
          case SceneKind::kCylinder: return distance_value(c, cyl);
          case SceneKind::kMesh: return distance_value(c, mesh);
        }
      }
      const Box b = box_at(s);
      switch (kind) {
        case SceneKind::kSphere: return distance_value(b, sphere);
        case SceneKind::kCapsule: return distance_value(b, cap);
        case SceneKind::kBox: return distance_value(b, box);
        case SceneKind::kCylinder: return distance_value(b, cyl);
        case SceneKind::kMesh: return distance_value(b, mesh);
      }
      return 0.0;
    };
    // Along a ray from inside the scene shape the signed distance of two convex shapes only grows.
    double lo = 0.0, hi = 2.0;
    for (int k = 0; k < 100; ++k) (exact_at(0.5 * (lo + hi)) < gap ? lo : hi) = 0.5 * (lo + hi);
    const double s = 0.5 * (lo + hi);
    Pose p;
    p.exact = exact_at(s);
    if (robot_box) {
      const Box b = box_at(s);
      p.geom_a = "<geom name='a' type='box' size='" + vec(b.half_extents) + "' pos='" + vec(b.center) +
                 "' quat='" + quat(b.rotation) + "'/>";
    } else {
      const Capsule c = capsule_at(s);
      p.geom_a = "<geom name='a' type='capsule' size='" + format_number(c.radius) + "' fromto='" + vec(c.a) +
                 " " + vec(c.b) + "'/>";
    }
    switch (kind) {
      case SceneKind::kSphere:
        p.geom_b = "<geom name='b' type='sphere' size='" + format_number(sphere.radius) + "'/>";
        break;
      case SceneKind::kCapsule:
        p.geom_b = "<geom name='b' type='capsule' size='" + format_number(cap.radius) + "' fromto='" +
                   vec(cap.a) + " " + vec(cap.b) + "'/>";
        break;
      case SceneKind::kBox:
        p.geom_b = "<geom name='b' type='box' size='" + vec(box.half_extents) + "' quat='" + quat(box.rotation) +
                   "'/>";
        break;
      case SceneKind::kCylinder:
        p.geom_b = "<geom name='b' type='cylinder' size='" + format_number(cyl.radius) + "' fromto='" +
                   vec(-cyl.half_length * cyl.axis) + " " + vec(cyl.half_length * cyl.axis) + "'/>";
        break;
      case SceneKind::kMesh: {
        std::string vertices, faces;
        for (const Vector3d& v : mesh.vertices) vertices += vec(v) + " ";
        for (const auto& t : mesh.triangles)
          faces += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + " ";
        p.asset = "<mesh name='m' vertex='" + vertices + "' face='" + faces + "'/>";
        p.geom_b = "<geom name='b' type='mesh' mesh='m'/>";
      }
    }
    return p;
  }

 private:
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  Eigen::Matrix3d rotation() {
    return Eigen::Quaterniond(Eigen::Vector4d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1))
                                  .normalized())
        .toRotationMatrix();
  }
  std::mt19937 rng_;
};

// The least distance MuJoCo reports for the pair (+inf: no contact), with margin = gap = `margin`.
double mujoco_distance(const Pose& p, double margin) {
  const std::string xml = "<mujoco><asset>" + p.asset + "</asset><worldbody><body><freejoint/>" + p.geom_a +
                          "</body>" + p.geom_b + "</worldbody><contact><pair geom1='a' geom2='b' margin='" +
                          format_number(margin) + "' gap='" + format_number(margin) + "'/></contact></mujoco>";
  const auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  EXPECT_EQ(mj_makeEmptyFileVFS(vfs.get(), "pair.xml", static_cast<int>(xml.size())), 0);
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "pair.xml")], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML("pair.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) {
    ADD_FAILURE() << error;
    return 0.0;
  }
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  double least = std::numeric_limits<double>::infinity();
  for (int c = 0; c < d->ncon; ++c) least = std::min(least, static_cast<double>(d->contact[c].dist));
  mj_deleteData(d);
  mj_deleteModel(m);
  return least;
}

// The sim model of the UR5e with the box-palm tool (capsules and boxes) in a scene of one obstacle per kind.
const SimModel& every_kind_model() {
  static const SimModel sim = [] {
    const RobotModel robot = RobotModel::load(RobotFiles{test::source_path("models/ur5e.urdf"), "", "",
                                                         test::source_path("tests/data/tools/box_palm_gripper.yaml")});
    Scene scene = test::kitchen().scene;
    scene.obstacles.clear();
    auto add = [&](Obstacle o, const std::string& n, ObstacleKind kind) {
      o.name = n;
      o.kind = kind;
      update_bound(o);
      scene.obstacles.push_back(o);
    };
    Obstacle o;
    o.box = Box{Vector3d(2, 0, 0), Eigen::Matrix3d::Identity(), Vector3d(0.1, 0.1, 0.1)};
    add(o, "box", ObstacleKind::kBox);
    o.sphere = Sphere{Vector3d(2, 1, 0), 0.1};
    add(o, "sphere", ObstacleKind::kSphere);
    o.capsule = Capsule{Vector3d(2, 2, 0), Vector3d(2, 2, 0.2), 0.1};
    add(o, "capsule", ObstacleKind::kCapsule);
    o.cylinder = Cylinder{Vector3d(2, -1, 0), Vector3d::UnitZ(), 0.1, 0.1};
    add(o, "cylinder", ObstacleKind::kCylinder);
    o.mesh = box_mesh(Box{Vector3d(2, -2, 0), Eigen::Matrix3d::Identity(), Vector3d(0.1, 0.1, 0.1)});
    add(o, "mesh", ObstacleKind::kMesh);
    return SimModel::build(World(robot, scene));
  }();
  return sim;
}

// The margin MuJoCo applies between a robot geom of the given type and scene/<kind>: the larger geom margin.
double built_margin(bool robot_box, SceneKind kind) {
  const SimModel& sim = every_kind_model();
  const mjModel* m = sim.model();
  const int scene = mj_name2id(m, mjOBJ_GEOM, (std::string("scene/") + name(kind)).c_str());
  EXPECT_GE(scene, 0);
  for (int g = 0; g < m->ngeom; ++g)
    if (sim.is_robot_geom(g) && m->geom_contype[g] != 0 &&
        m->geom_type[g] == (robot_box ? mjGEOM_BOX : mjGEOM_CAPSULE)) {
      EXPECT_EQ(m->geom_margin[g], m->geom_gap[g]);
      EXPECT_EQ(m->geom_margin[scene], m->geom_gap[scene]);
      return std::max(m->geom_margin[g], m->geom_margin[scene]);
    }
  ADD_FAILURE() << "no external robot geom of that type";
  return 0.0;
}

constexpr double kGaps_m[] = {1e-4, 2.5e-4, 5e-4, 1e-3, 1.5e-3, 2e-3};

struct Measured {
  int poses = 0, phantoms = 0, reported = 0;
  double worst_early = 0.0;  ///< max over reported contacts of exact - MuJoCo's distance
};

Measured measure(bool robot_box, SceneKind kind, double margin, int poses) {
  PairSampler sampler(17 + 7 * static_cast<int>(kind) + (robot_box ? 100 : 0));
  Measured out;
  for (int i = 0; i < poses; ++i) {
    const double gap = kGaps_m[i % 6];
    const Pose p = sampler.sample(robot_box, kind, gap);
    EXPECT_NEAR(p.exact, gap, 1e-8);
    const double d = mujoco_distance(p, margin);
    ++out.poses;
    if (d < 0.0) ++out.phantoms;
    if (std::isfinite(d)) {
      ++out.reported;
      out.worst_early = std::max(out.worst_early, p.exact - d);
    }
  }
  return out;
}

#ifdef __SANITIZE_ADDRESS__
constexpr int kPoses = 36;  // each pose compiles a MuJoCo model: 3-10x slower under ASan
#else
constexpr int kPoses = 180;
#endif
// The former setting's errors are a property of the worst poses: 36 random poses (the sanitizer build's count
// above) found at most 0.12-0.78 mm early where 180 find 2.3-5.6 mm, so that test always takes all 180.
constexpr int kPosesOfTheFormerSetting = 180;

TEST(ContactMargins, EveryRobotScenePairGetsTheMarginOnlyWhereMujocoIsExact) {
  const double margin = SimOptions{}.contact_margin_m;
  for (const bool robot_box : {false, true})
    for (const SceneKind kind :
         {SceneKind::kSphere, SceneKind::kCapsule, SceneKind::kBox, SceneKind::kCylinder, SceneKind::kMesh}) {
      const bool exact = mujoco_distance_is_exact(robot_box ? mjGEOM_BOX : mjGEOM_CAPSULE,
                                                  kind == SceneKind::kSphere    ? mjGEOM_SPHERE
                                                  : kind == SceneKind::kCapsule ? mjGEOM_CAPSULE
                                                  : kind == SceneKind::kBox     ? mjGEOM_BOX
                                                  : kind == SceneKind::kCylinder ? mjGEOM_CYLINDER
                                                                                : mjGEOM_MESH);
      // A robot box against a scene box keeps the scene box's margin (it is the capsules' near-miss margin).
      const double expected = exact || (robot_box && kind == SceneKind::kBox) ? margin : 0.0;
      EXPECT_EQ(built_margin(robot_box, kind), expected) << (robot_box ? "box-" : "capsule-") << name(kind);
    }
  // Self pairs: the margin unless both are boxes.
  const SimModel& sim = every_kind_model();
  const mjModel* m = sim.model();
  ASSERT_GT(m->npair, 0);
  for (int p = 0; p < m->npair; ++p) {
    const bool box_box = m->geom_type[m->pair_geom1[p]] == mjGEOM_BOX && m->geom_type[m->pair_geom2[p]] == mjGEOM_BOX;
    EXPECT_EQ(m->pair_margin[p], box_box ? 0.0 : margin);
    EXPECT_EQ(m->pair_gap[p], m->pair_margin[p]);
  }
}

// The fixed behaviour: with the margins the sim model builds, MuJoCo reports no contact at distance < 0 for
// shapes 0.1-2 mm apart, and where the margin is kept its distances are the exact ones.
TEST(ContactMargins, MujocoReportsNoPenetrationBetweenShapesThatAreApart) {
  for (const bool robot_box : {false, true})
    for (const SceneKind kind :
         {SceneKind::kSphere, SceneKind::kCapsule, SceneKind::kBox, SceneKind::kCylinder, SceneKind::kMesh}) {
      const std::string pair = std::string(robot_box ? "box-" : "capsule-") + name(kind);
      const double margin = built_margin(robot_box, kind);
      const Measured r = measure(robot_box, kind, margin, kPoses);
      if (robot_box && kind == SceneKind::kBox) {
        // MuJoCo's box-box routine, the one inexact pair left (the verifier re-measures its contacts): early by
        // up to 1.0 mm at the 5 mm margin in this sample, so bound it at 0.3 x the margin.
        EXPECT_LE(r.worst_early, 0.3 * margin) << pair;
        continue;
      }
      EXPECT_EQ(r.phantoms, 0) << pair << ": " << r.phantoms << " of " << r.poses << " poses apart reported at < 0";
      if (margin > 0.0) {
        EXPECT_EQ(r.reported, r.poses) << pair << ": every gap below the margin is a reported near miss";
        EXPECT_LT(r.worst_early, 1e-6) << pair;
      } else {
        EXPECT_EQ(r.reported, 0) << pair << ": margin 0 reports only shapes that intersect";
      }
    }
}

// The measurement behind the rule: the same poses with the former 5 mm margin on every pair. The pairs the
// sim now gives margin 0 report contacts well before the shapes touch, some at distance < 0; the exact ones
// do not. (If a MuJoCo release made these exact, this test says the margin can come back.)
TEST(ContactMargins, AMarginOnEveryPairMadeMujocoReportContactsBeforeTheShapesTouch) {
  const double margin = 0.005;
  for (const bool robot_box : {false, true})
    for (const SceneKind kind : {SceneKind::kCylinder, SceneKind::kMesh}) {
      const Measured r = measure(robot_box, kind, margin, kPosesOfTheFormerSetting);
      EXPECT_GT(r.worst_early, 1e-3) << (robot_box ? "box-" : "capsule-") << name(kind);
    }
  int phantoms = 0;
  for (const SceneKind kind : {SceneKind::kCylinder, SceneKind::kMesh})
    phantoms += measure(false, kind, margin, kPosesOfTheFormerSetting).phantoms;
  EXPECT_GT(phantoms, 0) << "capsules against cylinders and meshes 0.1-2 mm apart";
  EXPECT_LT(measure(false, SceneKind::kBox, margin, kPosesOfTheFormerSetting).worst_early, 1e-6);
}

}  // namespace
}  // namespace knotspan
