// `knotspan bench --shard I/N` and `--merge`: the merged shards are the unsharded run row for row (wall times
// aside), and shards of another configuration, a missing shard or a shard given twice are bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace {

using knotspan::test::read_text;
using knotspan::test::run_knotspan;
using knotspan::test::temp_dir;

// runs.csv lines without the wall-time columns compute_s..solver_s (6-9) and qp_s (15).
std::vector<std::string> rows_without_times(const std::string& csv) {
  std::ifstream in(csv);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    std::stringstream ss(line);
    std::string kept, cell;
    for (int i = 0; std::getline(ss, cell, ','); ++i)
      if ((i < 6 || i > 9) && i != 15) kept += cell + ",";
    rows.push_back(kept);
  }
  return rows;
}

const std::string kConfig =
    "bench --methods spdup3,analytic --tasks 8,40,41 --runs 2 --seed 5 --guess paper --out ";

TEST(BenchShard, MergedShardsEqualTheUnshardedRun) {
  const std::string dir = temp_dir("bench_shard");
  ASSERT_EQ(run_knotspan(kConfig + dir + "/full").code, 0);
  for (int i = 0; i < 3; ++i) {
    const auto r = run_knotspan(kConfig + dir + "/s" + std::to_string(i) + " --shard " + std::to_string(i) + "/3");
    ASSERT_EQ(r.code, 0) << r.out;
  }
  // Shard i holds the (task, run) pairs i and i + 3 of 6, for both methods.
  EXPECT_EQ(rows_without_times(dir + "/s1/runs.csv").size(), 1u + 2 * 2);
  const auto merged = run_knotspan(kConfig + dir + "/merged --merge " + dir + "/s2 " + dir + "/s0 " + dir + "/s1");
  ASSERT_EQ(merged.code, 0) << merged.out;
  const auto full = rows_without_times(dir + "/full/runs.csv");
  ASSERT_EQ(full.size(), 1u + 2 * 3 * 2);
  EXPECT_EQ(rows_without_times(dir + "/merged/runs.csv"), full);
  // The summary's table is computed from the rows alone: the same up to the wall-time rows.
  const std::string a = read_text(dir + "/full/summary.md"), b = read_text(dir + "/merged/summary.md");
  for (const char* line : {"| N_eval (mean) |", "| success (true limits", "| median duration T"}) {
    const auto pa = a.find(line), pb = b.find(line);
    ASSERT_NE(pa, std::string::npos) << line;
    ASSERT_NE(pb, std::string::npos) << line;
    EXPECT_EQ(a.substr(pa, a.find('\n', pa) - pa), b.substr(pb, b.find('\n', pb) - pb));
  }

  // Another configuration: rejected naming the shard's configuration file and the field.
  const auto other = run_knotspan(
      "bench --methods spdup3,analytic --tasks 8,40,41 --runs 2 --seed 6 --guess paper --out " + dir +
      "/bad --merge " + dir + "/s0 " + dir + "/s1 " + dir + "/s2");
  EXPECT_EQ(other.code, 2) << other.out;
  EXPECT_NE(other.out.find(dir + "/s0/bench_config.json: seed: differs"), std::string::npos) << other.out;
  const auto missing = run_knotspan(kConfig + dir + "/bad --merge " + dir + "/s0 " + dir + "/s2");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("shard 1/3 missing"), std::string::npos) << missing.out;
  const auto twice = run_knotspan(kConfig + dir + "/bad --merge " + dir + "/s0 " + dir + "/s0");
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.out.find("given twice"), std::string::npos) << twice.out;
  const auto unsharded = run_knotspan(kConfig + dir + "/bad --merge " + dir + "/s0 " + dir + "/full");
  EXPECT_EQ(unsharded.code, 2);
  EXPECT_NE(unsharded.out.find("count 1 but"), std::string::npos) << unsharded.out;
  // A key the configuration does not have is refused by the format's schema, not ignored.
  std::filesystem::copy(dir + "/s0", dir + "/s0x");
  knotspan::test::edit_file(dir + "/s0x/bench_config.json", "\"runs\":", "\"rnus\": 2, \"runs\":");
  const auto unknown = run_knotspan(kConfig + dir + "/bad --merge " + dir + "/s0x " + dir + "/s1 " + dir + "/s2");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.out.find(dir + "/s0x/bench_config.json: rnus: unknown key 'rnus' (did you mean 'runs'?)"),
            std::string::npos)
      << unknown.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad/runs.csv"));
}

TEST(BenchShard, BadShardIsInputError) {
  for (const char* s : {"3/3", "1", "1/0", "a/b", "1/2x"}) {
    const auto r = run_knotspan(std::string("bench --tasks 8 --runs 1 --shard ") + s);
    EXPECT_EQ(r.code, 2) << s;
    EXPECT_NE(r.out.find("--shard: '" + std::string(s) + "' is not I/N"), std::string::npos) << r.out;
  }
  const auto both = run_knotspan("bench --tasks 8 --runs 1 --shard 0/2 --merge a b");
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.out.find("exclude one another"), std::string::npos) << both.out;
}

}  // namespace
