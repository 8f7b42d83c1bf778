// The verifier re-measures every contact MuJoCo reports as penetrating with the exact distance of the two
// planner shapes at MuJoCo's pose (sim/contact_check.hpp): a contact the exact distance refutes is reported
// apart as the simulator's approximation, a real one stays a collision. Members of the family: every pair MuJoCo
// measures exactly (the re-measurement must agree with it), a mesh whose convex hull MuJoCo collides with (a
// concavity the robot sits in: MuJoCo penetrates the hull, the exact distance is positive), and a real contact.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <map>
#include <random>

#include "planner/geometry/mesh.hpp"
#include "planner/robot/kinematics.hpp"
#include "planner/robot/self_collision.hpp"
#include "sim/contact_check.hpp"
#include "sim/report_writers.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"
#include "sim_fixture.hpp"
#include "support/random_configuration.hpp"

namespace knotspan {
namespace {

using Eigen::Vector3d;

// MuJoCo's capsule-box, capsule-capsule and capsule-sphere distances are exact (test_contact_margins.cpp): on
// random kitchen poses the re-measured distance of every contact MuJoCo reports apart (within the margin)
// is MuJoCo's own, so each geom is re-measured on the right planner shape at the right pose.
TEST(ContactCheck, TheExactDistanceOfAKitchenNearMissIsMujocosOwn) {
  const auto& k = test::kitchen();
  const SimModel sim = SimModel::build(World(k.robot, k.scene));
  SimData data(sim);
  mjData* d = data.get();
  std::mt19937 rng(5);
  int near_misses = 0, penetrating = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const JointVector q = test::random_q(k.robot, rng);
    for (int i = 0; i < k.robot.dof(); ++i) d->qpos[sim.qpos_address(i)] = q[i];
    mj_forward(sim.model(), d);
    FrameState fs;
    forward_kinematics(k.robot, q.data(), fs);
    // MuJoCo gives a pair up to two contacts (capsule-box, capsule-capsule), each its own point's distance:
    // the pair's distance is the least of them.
    std::map<std::pair<int, int>, const mjContact*> pairs;
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      const mjContact*& least = pairs[{con.geom1, con.geom2}];
      if (!least || con.dist < least->dist) least = &con;
    }
    for (const auto& [geoms, con] : pairs) {
      const double exact = exact_contact_distance(sim, fs, *con);
      const std::string subject = sim.geom_name(geoms.first) + " vs " + sim.geom_name(geoms.second);
      ASSERT_TRUE(std::isfinite(exact)) << subject;
      if (con->dist > 0.0) {
        EXPECT_NEAR(exact, con->dist, 1e-6) << subject;
        ++near_misses;
      } else {
        EXPECT_LT(exact, kExactContactTolerance_m) << subject;
        ++penetrating;
      }
    }
  }
  EXPECT_GT(near_misses, 10);
  EXPECT_GT(penetrating, 10);
}

// A block at the end of the UR5e's wrist_3 capsule at kitchen task 0's start, its top face crossing the
// capsule's end cap by `overlap_m`. With a dimple the mesh is concave: its top face is four triangles down to a
// point `dimple_m` below the face's centre, under the cap, so the capsule is clear of the mesh but inside its
// hull.
struct Block {
  Scene scene;
  JointVector q;
  double exact = 0.0;  ///< wrist_3's exact distance to the block
};

Block block_under_wrist(double overlap_m, double dimple_m) {
  const auto& k = test::kitchen();
  Block out;
  out.q = k.tasks.tasks[0].start.q;
  FrameState fs;
  forward_kinematics(k.robot, out.q.data(), fs);
  int wrist = 0;
  while (k.robot.shapes[wrist].name != "wrist_3") ++wrist;
  const Capsule c = world_shape(k.robot, fs, wrist).capsule;
  // The block goes beyond one end of the capsule, its top face across the capsule's axis: the first end that
  // leaves every other shape 5 mm clear of the whole block (the dimpled one's hull).
  for (const double sign : {1.0, -1.0}) {
      const Vector3d tip = sign > 0.0 ? c.b : c.a;
      const Vector3d n = sign * (c.a - c.b).normalized();  // from the block up to the capsule
      const Vector3d side = n.unitOrthogonal();
      const Vector3d top = tip - (c.radius - overlap_m) * n;
      const double width = 2.0 * c.radius + 0.03, height = 0.05;
      Box box;
      box.center = top - 0.5 * height * n;
      box.rotation.col(0) = side;
      box.rotation.col(1) = n.cross(side);
      box.rotation.col(2) = n;
      box.half_extents = Vector3d(0.5 * width, 0.5 * width, 0.5 * height);
      const Mesh flat = box_mesh(box);
      std::vector<Vector3d> vertices = flat.vertices;
      std::vector<std::array<int, 3>> triangles;
      auto on_top = [&](int v) { return (vertices[v] - box.center).dot(n) > 0.0; };
      std::vector<std::array<int, 2>> rim;
      for (const auto& t : flat.triangles) {
        if (!(dimple_m > 0.0 && on_top(t[0]) && on_top(t[1]) && on_top(t[2]))) {
          triangles.push_back(t);
          continue;
        }
        for (int e = 0; e < 3; ++e) rim.push_back({t[e], t[(e + 1) % 3]});
      }
      if (dimple_m > 0.0) {
        // The top quad's outline: the edges of its two triangles but their shared diagonal (run both ways).
        vertices.push_back(top - dimple_m * n);
        const int bottom = static_cast<int>(vertices.size()) - 1;
        for (const auto& e : rim) {
          bool diagonal = false;
          for (const auto& f : rim) diagonal = diagonal || (f[0] == e[1] && f[1] == e[0]);
          if (!diagonal) triangles.push_back({e[0], e[1], bottom});
        }
      }
      Obstacle o;
      o.name = "block";
      o.kind = ObstacleKind::kMesh;
      const std::string error =
          make_mesh(vertices, triangles, Vector3d::Ones(), Eigen::Matrix3d::Identity(), Vector3d::Zero(), o.mesh);
      EXPECT_EQ(error, "");
      update_bound(o);
      Scene scene = k.scene;
      Obstacle hull;
      hull.name = "hull";
      hull.kind = ObstacleKind::kBox;
      hull.box = box;
      update_bound(hull);
      scene.obstacles = {hull};
      const ClearanceReport r = clearance(k.robot, scene, out.q.data());
      scene.obstacles = {o};
      bool others_clear = r.self.distance > 0.0;
      for (std::size_t e = 0; e < k.robot.external_shapes.size(); ++e)
        if (k.robot.external_shapes[e] != wrist) others_clear = others_clear && r.external[e].distance > 0.005;
      if (!others_clear) continue;
      out.scene = scene;
      out.exact = obstacle_distance(world_shape(k.robot, fs, wrist), scene.obstacles[0]);
      return out;
    }
  ADD_FAILURE() << "no side of wrist_3 leaves the other shapes clear";
  return out;
}

VerifyReport hold_still(const Block& b) {
  const SimModel sim = SimModel::build(World(test::kitchen().robot, b.scene));
  return verify(sim, test::line_spline(b.q, b.q, 0.3));
}

TEST(ContactCheck, AContactInAMeshConcavityIsTheSimulatorsApproximationNotACollision) {
  const Block b = block_under_wrist(0.5e-3, 0.03);
  ASSERT_GT(b.exact, 1e-3) << "the capsule is clear of the dimpled mesh";
  const VerifyReport r = hold_still(b);
  EXPECT_EQ(r.find(check::kCollision), nullptr);
  EXPECT_EQ(r.contact_steps, 0);
  EXPECT_EQ(r.max_penetration, 0.0);
  ASSERT_EQ(r.approximate_contacts.size(), 1u);
  const ApproximateContact& a = r.approximate_contacts.front();
  EXPECT_EQ(a.subject, "robot/wrist_3 vs scene/block");
  EXPECT_GT(a.steps, 100);  // the whole hold
  EXPECT_EQ(a.steps, r.approximate_contact_steps);
  // MuJoCo's hull is crossed by the overlap (the arm sags a little under the contact force); the exact
  // distance is the capsule's to the dimple, as the planner measures it at the held pose.
  EXPECT_GT(a.worst_mujoco_depth, 0.2e-3);
  EXPECT_NEAR(a.exact_distance, b.exact, 1e-3);
  EXPECT_GT(a.min_exact_distance, 0.0);
  // The least contact distance is the exact one, here beyond the margin, so the margin itself.
  EXPECT_EQ(r.min_contact_distance, std::min(SimOptions{}.contact_margin_m, a.min_exact_distance));
  const nlohmann::json j = nlohmann::json::parse(verify_json_text(r));
  const nlohmann::json& s = j["contacts"]["simulator_approximations"];
  EXPECT_EQ(s["count"], 1);
  EXPECT_EQ(s["steps"], a.steps);
  EXPECT_EQ(s["contacts"][0]["subject"], a.subject);
  EXPECT_DOUBLE_EQ(s["contacts"][0]["exact_distance"].get<double>(), a.exact_distance);
  EXPECT_EQ(j["contacts"]["penetrating_steps"], 0);
}

TEST(ContactCheck, ARealContactStaysACollision) {
  const Block b = block_under_wrist(2e-3, 0.0);
  ASSERT_LT(b.exact, -1.5e-3);
  const VerifyReport r = hold_still(b);
  const Violation* v = r.find(check::kCollision, "robot/wrist_3 vs scene/block");
  ASSERT_NE(v, nullptr);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(v->first_time, 0.0);
  EXPECT_GT(r.contact_steps, 0);
  EXPECT_TRUE(r.approximate_contacts.empty());
}

}  // namespace
}  // namespace knotspan
