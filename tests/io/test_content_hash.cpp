// The content hash is FNV-1a 64 as specified, and it sees every byte of a file.
#include <gtest/gtest.h>

#include <fstream>

#include "planner/util/content_hash.hpp"
#include "planner/util/errors.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

TEST(ContentHash, Fnv1a64MatchesThePublishedTestVectors) {
  // Test vectors from the FNV reference (http://www.isthe.com/chongo/tech/comp/fnv/).
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(ContentHash, OneChangedByteChangesTheFileHashAndAMissingFileIsNamed) {
  const std::string dir = test::temp_dir("hash");
  std::ofstream(dir + "/a.txt") << "effort=\"150.0\"";
  std::ofstream(dir + "/b.txt") << "effort=\"150.1\"";
  const std::string a = file_content_hash(dir + "/a.txt");
  EXPECT_EQ(a.rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(a.size(), 8u + 16u);
  EXPECT_EQ(a, file_content_hash(dir + "/a.txt"));
  EXPECT_NE(a, file_content_hash(dir + "/b.txt"));
  try {
    file_content_hash(dir + "/missing.urdf");
    FAIL() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.urdf"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace knotspan
