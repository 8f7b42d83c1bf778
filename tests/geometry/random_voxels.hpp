#pragma once
// Random occupied-voxel sets for the occupancy tests: a few random-walk blobs, a one-voxel-thick slab with
// holes (a scanned surface) and scattered single voxels. Fixed seeds only.
#include <Eigen/Core>
#include <random>
#include <vector>

namespace knotspan::test {

inline std::vector<Eigen::Vector3i> random_voxels(unsigned seed, int blobs = 4, int walk = 300) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> cell(-12, 12), step(-1, 1), coin(0, 9);
  std::vector<Eigen::Vector3i> v;
  for (int b = 0; b < blobs; ++b) {
    Eigen::Vector3i p(cell(rng), cell(rng), cell(rng));
    for (int i = 0; i < walk; ++i) {
      v.push_back(p);
      p += Eigen::Vector3i(step(rng), step(rng), step(rng));
    }
  }
  const int z = cell(rng);
  for (int x = -10; x < 10; ++x)
    for (int y = -10; y < 10; ++y)
      if (coin(rng) != 0) v.emplace_back(x, y, z);
  for (int i = 0; i < 40; ++i) v.emplace_back(cell(rng), cell(rng), cell(rng));
  return v;
}

}  // namespace knotspan::test
