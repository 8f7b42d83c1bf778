#include "python/src/file_bundle.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "planner/io/atomic_file.hpp"
#include "planner/util/content_hash.hpp"
#include "planner/util/errors.hpp"

namespace knotspan::python {

namespace fs = std::filesystem;

namespace {

std::string normal_absolute(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

std::string read_bytes(const std::string& path, const std::string& what) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw_input_error(path, "", what + " cannot be pickled: cannot read the file (" + ec.message() + ")");
  if (size > kMaxBundledFileBytes)
    throw_input_error(path, "",
                      what + " cannot be pickled: " + std::to_string(size) + " bytes, above the largest " +
                          std::to_string(kMaxBundledFileBytes) + " (kMaxBundledFileBytes)");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (!in) throw_input_error(path, "", what + " cannot be pickled: cannot read the file");
  return ss.str();
}

// This process's folder for unpickled models: a fork gets its own (the parent removes its folder when it exits).
class ProcessFolder {
 public:
  ~ProcessFolder() {
    if (!path_.empty() && pid_ == getpid()) {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
  }
  const std::string& get() {
    if (path_.empty() || pid_ != getpid()) {
      std::string pattern = (fs::temp_directory_path() / "knotspan-models-XXXXXX").string();
      if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary folder " + pattern);
      path_ = pattern;
      pid_ = getpid();
    }
    return path_;
  }

 private:
  std::string path_;
  pid_t pid_ = 0;
};

std::mutex& folder_mutex() {
  static std::mutex m;
  return m;
}

ProcessFolder& process_folder() {
  static ProcessFolder f;
  return f;
}

void check_relative(const std::string& relative) {
  const fs::path p(relative);
  bool climbs = false;
  for (const fs::path& part : p) climbs = climbs || part == "..";
  if (relative.empty() || p.is_absolute() || climbs)
    throw_input_error("", "pickle", "file name '" + relative + "' is not a plain path below the model's folder");
}

}  // namespace

std::string FileBundle::relative_of(const std::string& path) const {
  if (path.empty()) return "";
  const std::string key = normal_absolute(path);
  for (const BundledFile& f : files)
    if (f.source == key) return f.relative;
  throw std::logic_error("file_bundle: " + path + " is not in the bundle");
}

FileBundle bundle_files(const std::vector<std::string>& paths, const std::string& what) {
  std::vector<std::string> sources;
  for (const std::string& p : paths) {
    if (p.empty()) continue;
    const std::string a = normal_absolute(p);
    if (std::find(sources.begin(), sources.end(), a) == sources.end()) sources.push_back(a);
  }
  FileBundle b;
  if (sources.empty()) return b;
  fs::path root = fs::path(sources.front()).parent_path();
  for (const std::string& s : sources) {
    const fs::path dir = fs::path(s).parent_path();
    fs::path common;
    auto a = root.begin(), d = dir.begin();
    for (; a != root.end() && d != dir.end() && *a == *d; ++a, ++d) common /= *a;
    root = common;
  }
  for (const std::string& s : sources)
    b.files.push_back(BundledFile{fs::path(s).lexically_relative(root).string(), read_bytes(s, what), s});
  return b;
}

std::string materialize(const FileBundle& bundle) {
  std::string fingerprint;
  for (const BundledFile& f : bundle.files) {
    check_relative(f.relative);
    fingerprint += f.relative + '\0' + std::to_string(f.bytes.size()) + '\0' + f.bytes;
  }
  const std::string hash = content_hash(fingerprint);
  const std::lock_guard<std::mutex> lock(folder_mutex());
  const fs::path folder = fs::path(process_folder().get()) / hash.substr(hash.find(':') + 1);
  if (fs::is_directory(folder)) return folder.string();
  // Written whole, then renamed: a failure part-way leaves no folder that a later unpickle would take as done.
  const fs::path partial = folder.string() + ".partial";
  std::error_code ec;
  fs::remove_all(partial, ec);
  for (const BundledFile& f : bundle.files) {
    const fs::path to = partial / f.relative;
    fs::create_directories(to.parent_path());
    std::ofstream out(to, std::ios::binary);
    out.write(f.bytes.data(), static_cast<std::streamsize>(f.bytes.size()));
    out.close();
    if (!out) throw OutputError("cannot write " + to.string() + " (unpickling a model)");
  }
  fs::create_directories(partial);  // a bundle without files still gets its folder
  fs::rename(partial, folder);
  return folder.string();
}

}  // namespace knotspan::python
