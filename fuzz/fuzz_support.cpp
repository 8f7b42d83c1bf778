#include "fuzz/fuzz_support.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <typeinfo>

#include "planner/util/errors.hpp"

namespace knotspan::fuzz {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void die(const std::string& message) {
  std::fprintf(stderr, "fuzz: %s\n", message.c_str());
  std::fflush(stderr);
  std::abort();
}

std::string make_scratch_dir() {
  // run-fuzz.sh points this at a folder it deletes afterwards, because crash exits skip atexit handlers.
  const char* env = std::getenv("KNOTSPAN_FUZZ_SCRATCH");
  const std::string base = env && *env ? env : fs::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
  std::string pattern = base + "/knotspan-fuzz-XXXXXX";
  if (!mkdtemp(pattern.data())) die("cannot create a scratch folder under " + base);
  return pattern;
}

}  // namespace

const std::string& scratch_dir() {
  // Heap-allocated and never freed: a static string would be destroyed before the atexit handler runs.
  static const std::string* dir = [] {
    const auto* d = new std::string(make_scratch_dir());
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(scratch_dir(), ec);
    });
    return d;
  }();
  return *dir;
}

void write_file(const std::string& path, const uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) die("cannot write " + path);
}

std::string copy_source_file(const std::string& relative, const std::string& new_name) {
  const std::string to = scratch_dir() + "/" + new_name;
  std::error_code ec;
  fs::copy_file(fs::path(KNOTSPAN_SOURCE_DIR) / relative, to, fs::copy_options::overwrite_existing, ec);
  if (ec) die("cannot copy " + relative + ": " + ec.message());
  return to;
}

void expect_input_error_only(const char* what, const std::function<void()>& parse) {
  try {
    parse();
  } catch (const InputError&) {
    // The documented way to reject bad input.
  } catch (const std::exception& e) {
    die(std::string(what) + " threw " + typeid(e).name() + " instead of InputError: " + e.what());
  } catch (...) {
    die(std::string(what) + " threw a non-std exception instead of InputError");
  }
}

}  // namespace knotspan::fuzz
