#include "planner/problem/grid_basis.hpp"

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <tuple>

namespace knotspan {

namespace {
// A sweep over spline sizes would otherwise keep every table it ever built (a few hundred kB each).
constexpr std::size_t kMaxTables = 8;
}  // namespace

std::shared_ptr<const std::vector<SampleBasis>> grid_basis(const BSplineBasis& basis, int intervals) {
  if (intervals < 1)
    throw std::invalid_argument("grid_basis: intervals must be >= 1, got " + std::to_string(intervals));
  using Key = std::tuple<int, int, int>;
  static std::mutex mutex;
  static std::map<Key, std::shared_ptr<const std::vector<SampleBasis>>> tables;
  const Key key{basis.degree(), basis.num_control(), intervals};
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = tables.find(key);
    if (it != tables.end()) return it->second;
  }
  // Built outside the lock (two threads may both build the first table; one is kept, both are equal).
  auto table = std::make_shared<std::vector<SampleBasis>>();
  table->reserve(static_cast<std::size_t>(intervals) + 1);
  for (int k = 0; k <= intervals; ++k)
    table->push_back(sample_basis(basis, static_cast<double>(k) / intervals));
  const std::lock_guard<std::mutex> lock(mutex);
  if (tables.size() >= kMaxTables) tables.clear();  // holders keep theirs alive
  return tables.emplace(key, std::move(table)).first->second;
}

}  // namespace knotspan
