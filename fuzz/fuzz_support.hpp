#pragma once
// Shared plumbing of the parser fuzz targets: the parsers read paths, so every input goes through a file in a
// per-process scratch folder, and only InputError counts as a correct rejection.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace knotspan::fuzz {

// A fresh folder for this process under $KNOTSPAN_FUZZ_SCRATCH, else /dev/shm (so the per-input writes
// stay in memory), else /tmp; removed at a normal exit.
const std::string& scratch_dir();

// Writes `size` bytes to `path`, replacing it; aborts when that fails, since every later result would be
// about the wrong file.
void write_file(const std::string& path, const uint8_t* data, std::size_t size);

// Copies a file of the source tree (e.g. "models/ur5e.urdf") into the scratch folder and returns its new
// path.
std::string copy_source_file(const std::string& relative, const std::string& new_name);

// Runs `parse`: returning or throwing InputError is the contract, any other exception aborts with its type
// and message so that libFuzzer records the input as a crash.
void expect_input_error_only(const char* what, const std::function<void()>& parse);

}  // namespace knotspan::fuzz
