#pragma once
// Reads the x, y, z of a point cloud file: PLY (ascii, binary_little_endian, binary_big_endian; the `vertex`
// element) or PCD (DATA ascii or binary; binary_compressed is refused). Other properties and fields are
// skipped; points with a non-finite coordinate (a depth camera's missing returns) are dropped.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace knotspan {

// Throws InputError naming `file` (the scene), `field` (where the path was given) and the cloud's path.
std::vector<Eigen::Vector3d> read_point_cloud(const std::string& path, const std::string& file,
                                              const std::string& field);

}  // namespace knotspan
