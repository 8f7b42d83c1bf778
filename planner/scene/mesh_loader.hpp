#pragma once
// Reads a triangle mesh file (.stl, .obj, .dae) with assimp, which stays out of this header.
#include <Eigen/Core>
#include <string>

#include "planner/geometry/mesh.hpp"

namespace knotspan {

// Loads `path`, applies world = rotation * (scale .* v) + center, and checks the surface is closed. Errors
// are InputErrors naming `file` (the scene) and `field` (where the path was given) plus the mesh path.
Mesh load_mesh(const std::string& path, const Eigen::Vector3d& scale, const Eigen::Matrix3d& rotation,
               const Eigen::Vector3d& center, const std::string& file, const std::string& field);

}  // namespace knotspan
