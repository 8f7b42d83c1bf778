#include "planner/world/clearance.hpp"

#include <algorithm>
#include <limits>

#include "planner/geometry/fcl_distance.hpp"
#include "planner/geometry/separation_certificate.hpp"

namespace knotspan {

namespace {

// The shape kinds share every obstacle dispatch.
template <typename Shape>
double shape_obstacle_distance(const Shape& c, const Obstacle& o, DistanceBackend backend) {
  if (backend == DistanceBackend::kFcl) {
    switch (o.kind) {
      case ObstacleKind::kBox:
        return fcl_distance(c, o.box).distance;
      case ObstacleKind::kSphere:
        return fcl_distance(c, o.sphere).distance;
      case ObstacleKind::kCapsule:
        return fcl_distance(c, o.capsule).distance;
      case ObstacleKind::kCylinder:
        return fcl_distance(c, o.cylinder).distance;
      case ObstacleKind::kMesh:  // FCL has no inside for a mesh: its value is only right when apart
        return fcl_distance(c, o.mesh).distance;
      case ObstacleKind::kOccupancy:  // likewise: FCL's octree reports overlap without a depth
        return fcl_distance(c, o.voxels).distance;
    }
  }
  switch (o.kind) {
    case ObstacleKind::kBox:
      return distance_value(c, o.box);
    case ObstacleKind::kSphere:
      return distance_value(c, o.sphere);
    case ObstacleKind::kCapsule:
      return distance_value(c, o.capsule);
    case ObstacleKind::kCylinder:
      return distance_value(c, o.cylinder);
    case ObstacleKind::kMesh:
      return distance_value(c, o.mesh);
    case ObstacleKind::kOccupancy:
      return distance_value(c, o.voxels);
  }
  return std::numeric_limits<double>::infinity();
}

template <typename Shape>
DistanceResult shape_obstacle_result(const Shape& c, const Obstacle& o) {
  switch (o.kind) {
    case ObstacleKind::kBox:
      return distance(c, o.box);
    case ObstacleKind::kSphere:
      return distance(c, o.sphere);
    case ObstacleKind::kCylinder:
      return distance(c, o.cylinder);
    case ObstacleKind::kMesh:
      return distance(c, o.mesh);
    case ObstacleKind::kOccupancy:
      return distance(c, o.voxels);
    case ObstacleKind::kCapsule:
      break;
  }
  return distance(c, o.capsule);
}

}  // namespace

double obstacle_distance(const Capsule& c, const Obstacle& o, DistanceBackend backend) {
  return shape_obstacle_distance(c, o, backend);
}
double obstacle_distance(const Box& b, const Obstacle& o, DistanceBackend backend) {
  return shape_obstacle_distance(b, o, backend);
}
double obstacle_distance(const RobotShape& s, const Obstacle& o, DistanceBackend backend) {
  return s.kind == RobotShapeKind::kBox ? shape_obstacle_distance(s.box(), o, backend)
                                        : shape_obstacle_distance(s.capsule, o, backend);
}

DistanceResult obstacle_distance_result(const Capsule& c, const Obstacle& o) {
  return shape_obstacle_result(c, o);
}
DistanceResult obstacle_distance_result(const Box& b, const Obstacle& o) {
  return shape_obstacle_result(b, o);
}
DistanceResult obstacle_distance_result(const RobotShape& s, const Obstacle& o) {
  return s.kind == RobotShapeKind::kBox ? shape_obstacle_result(s.box(), o)
                                        : shape_obstacle_result(s.capsule, o);
}

// A cheap lower bound on the capsule's distance to an obstacle: the exact distance from the capsule's centre
// to the obstacle, minus the capsule's reach (half length + radius). Far tighter than bounding spheres for
// the kitchen's thin slabs, whose bounding spheres are nearly a metre across.
double obstacle_lower_bound(const Obstacle& o, const Eigen::Vector3d& centre, double reach) {
  switch (o.kind) {
    case ObstacleKind::kBox: {
      const Eigen::Vector3d local = o.box.rotation.transpose() * (centre - o.box.center);
      const Eigen::Vector3d outside = (local.cwiseAbs() - o.box.half_extents).cwiseMax(0.0);
      return outside.norm() - reach;
    }
    case ObstacleKind::kSphere:
      return (centre - o.sphere.center).norm() - o.sphere.radius - reach;
    case ObstacleKind::kCylinder:  // signed, so it stays a lower bound (and 1-Lipschitz) inside too
      return point_cylinder_distance(centre, o.cylinder) - reach;
    case ObstacleKind::kMesh:
    case ObstacleKind::kOccupancy: {
      // Signed distance to the mesh's (the map's) oriented bounding box. The solid lies inside the box, so
      // outside it is nearer than the solid, and inside it the box's boundary is farther than the solid's:
      // in both cases box <= solid, and the capsule is within `reach` of its centre. 1-Lipschitz like any
      // signed distance to a convex set. (For a map "solid" is its union of boxes, whose penetration value
      // is a minimum of per-box signed distances, each >= the bounding box's.)
      const Box& b = o.kind == ObstacleKind::kMesh ? o.mesh.bounds : o.voxels.bounds;
      const Eigen::Vector3d q = (b.rotation.transpose() * (centre - b.center)).cwiseAbs() - b.half_extents;
      const double inside = std::min(q.maxCoeff(), 0.0);
      return q.cwiseMax(0.0).norm() + inside - reach;
    }
    case ObstacleKind::kCapsule:
      break;
  }
  return (centre - o.bound_center).norm() - o.bound_radius - reach;
}

namespace {

template <typename Shape>
NearestObstacle nearest_shape_obstacle(const Shape& c, const Eigen::Vector3d& centre, double reach,
                                       const Scene& scene, DistanceBackend backend) {
  NearestObstacle best{std::numeric_limits<double>::infinity(), -1};
  const int n = static_cast<int>(scene.obstacles.size());
  if (n == 0) return best;
  std::array<double, 64> bound_small;
  std::vector<double> bound_large;
  double* bound = bound_small.data();
  if (n > 64) {
    bound_large.resize(n);
    bound = bound_large.data();
  }
  int first = 0;
  for (int k = 0; k < n; ++k) {
    bound[k] = obstacle_lower_bound(scene.obstacles[k], centre, reach);
    if (bound[k] < bound[first]) first = k;
  }
  // Start from the most promising obstacle so that the bound prunes as much as possible; the bound is a true
  // lower bound, so skipping never changes the answer.
  best = {obstacle_distance(c, scene.obstacles[first], backend), first};
  for (int k = 0; k < n; ++k) {
    if (k == first || bound[k] >= best.distance) continue;
    const double d = obstacle_distance(c, scene.obstacles[k], backend);
    if (d < best.distance) best = {d, k};
  }
  return best;
}

}  // namespace

double capsule_obstacle_lower_bound(const Capsule& c, const Obstacle& o) {
  switch (o.kind) {
    case ObstacleKind::kBox:
      return capsule_box_lower_bound(c, o.box);
    case ObstacleKind::kMesh:  // the solid lies inside its bounding box
      return capsule_box_lower_bound(c, o.mesh.bounds);
    case ObstacleKind::kOccupancy:
      return capsule_box_lower_bound(c, o.voxels.bounds);
    default:
      return obstacle_lower_bound(o, 0.5 * (c.a + c.b), 0.5 * (c.b - c.a).norm() + c.radius);
  }
}

bool obstacle_farther_than(const RobotShape& s, const Obstacle& o, double distance, DistanceBackend backend) {
  if (s.kind != RobotShapeKind::kBox) {
    switch (o.kind) {
      case ObstacleKind::kBox:
        return capsule_box_farther_than(s.capsule, o.box, distance);
      case ObstacleKind::kMesh:  // the solid lies inside its bounding box
        return capsule_box_farther_than(s.capsule, o.mesh.bounds, distance);
      case ObstacleKind::kOccupancy:
        return capsule_box_farther_than(s.capsule, o.voxels.bounds, distance);
      default:
        break;
    }
  }
  return obstacle_distance(s, o, backend) > distance;
}

NearestObstacle nearest_obstacle(const Capsule& c, const Scene& scene, DistanceBackend backend) {
  return nearest_shape_obstacle(c, 0.5 * (c.a + c.b), 0.5 * (c.b - c.a).norm() + c.radius, scene, backend);
}

NearestObstacle nearest_obstacle(const RobotShape& s, const Scene& scene, DistanceBackend backend) {
  if (s.kind == RobotShapeKind::kBox)
    return nearest_shape_obstacle(s.box(), s.centre(), s.reach(), scene, backend);
  return nearest_obstacle(s.capsule, scene, backend);
}

ClearanceReport clearance(const RobotModel& model, const Scene& scene, const double* q,
                          DistanceBackend backend) {
  FrameState fs;
  forward_kinematics(model, q, fs);
  ShapeArray shapes;
  world_shapes(model, fs, shapes);
  ClearanceReport r;
  r.self = self_distance(model, shapes);
  for (std::size_t e = 0; e < model.external_shapes.size(); ++e) {
    r.external[e] = nearest_obstacle(shapes[model.external_shapes[e]], scene, backend);
    if (r.external[e].distance < r.min_external) {
      r.min_external = r.external[e].distance;
      r.min_external_index = static_cast<int>(e);
    }
  }
  return r;
}

bool is_clear(const RobotModel& model, const Scene& scene, const double* q, double self_min_m,
              const double* external_min_m, DistanceBackend backend) {
  FrameState fs;
  forward_kinematics(model, q, fs);
  ShapeArray shapes;
  world_shapes(model, fs, shapes);
  for (std::size_t e = 0; e < model.external_shapes.size(); ++e) {
    const RobotShape& c = shapes[model.external_shapes[e]];
    const Eigen::Vector3d centre = c.centre();
    const double reach = c.reach();
    for (const Obstacle& o : scene.obstacles) {
      if (obstacle_lower_bound(o, centre, reach) >= external_min_m[e]) continue;  // distance >= bound
      if (obstacle_distance(c, o, backend) < external_min_m[e]) return false;
    }
  }
  return model.self_pairs.empty() || !(self_distance(model, shapes).distance < self_min_m);
}

}  // namespace knotspan
