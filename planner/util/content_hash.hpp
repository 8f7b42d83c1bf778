#pragma once
// A file's content hash, so a trajectory can name the exact robot and scene files it was planned with.
// FNV-1a 64 (Fowler, Noll, Vo): not cryptographic, but any edit of a model file changes it, which is what
// the check is for; no dependency needed.
#include <cstdint>
#include <string>

namespace knotspan {

std::uint64_t fnv1a64(const std::string& bytes);

// "fnv1a64:<16 hex digits>" of `bytes` (a file's text before it is written).
std::string content_hash(const std::string& bytes);

// "fnv1a64:<16 hex digits>" of the file's bytes. Throws InputError naming the file when it cannot be read.
std::string file_content_hash(const std::string& path);

}  // namespace knotspan
