#include "planner/problem/grid_basis.hpp"

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <tuple>

namespace knotspan {

namespace {
// A sweep over spline sizes would otherwise keep every table it ever built (a few hundred kB each), and the
// largest problems' tables are 84 MB each (kMaxControlPoints, kMaxSamplesPerSpan: 251,001 points): at most
// this many tables and bytes are kept (the cache starts over when a new table would pass either).
constexpr std::size_t kMaxTables = 8;
constexpr std::size_t kMaxCachedBytes = std::size_t{128} << 20;
}  // namespace

std::shared_ptr<const std::vector<SampleBasis>> grid_basis(const BSplineBasis& basis, int intervals,
                                                           const std::function<bool()>& stop) {
  if (intervals < 1)
    throw std::invalid_argument("grid_basis: intervals must be >= 1, got " + std::to_string(intervals));
  using Key = std::tuple<int, int, int>;
  static std::mutex mutex;
  static std::map<Key, std::shared_ptr<const std::vector<SampleBasis>>> tables;
  static std::size_t cached_bytes = 0;
  const Key key{basis.degree(), basis.num_control(), intervals};
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = tables.find(key);
    if (it != tables.end()) return it->second;
  }
  // Built outside the lock (two threads may both build the first table; one is kept, both are equal).
  auto table = std::make_shared<std::vector<SampleBasis>>();
  table->reserve(static_cast<std::size_t>(intervals) + 1);
  for (int k = 0; k <= intervals; ++k) {
    if (stop && k % 4096 == 4095 && stop()) return nullptr;
    table->push_back(sample_basis(basis, static_cast<double>(k) / intervals));
  }
  const std::size_t bytes = table->size() * sizeof(SampleBasis);
  const std::lock_guard<std::mutex> lock(mutex);
  if (tables.size() >= kMaxTables || cached_bytes + bytes > kMaxCachedBytes) {  // holders keep theirs alive
    tables.clear();
    cached_bytes = 0;
  }
  const auto [it, added] = tables.emplace(key, std::move(table));
  if (added) cached_bytes += bytes;
  return it->second;
}

}  // namespace knotspan
