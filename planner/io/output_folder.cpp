#include "planner/io/output_folder.hpp"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "planner/util/errors.hpp"

namespace knotspan {

namespace {

namespace fs = std::filesystem;

std::string strip_trailing_slashes(std::string dir) {
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir;
}

fs::path parent_of(const fs::path& p) {
  return p.has_parent_path() && p.parent_path() != p ? p.parent_path() : fs::path(".");
}

// A full disk or a failing device is the environment (OutputError); anything else about the path is input.
[[noreturn]] void throw_path_error(const std::string& dir, const std::string& field, const std::string& what,
                                   int error) {
  if (error == ENOSPC || error == EDQUOT || error == EIO || error == EFBIG) throw_output_error(dir, error);
  throw_input_error(dir, field, what + " (" + std::strerror(error) + ")");
}

// The temporary of a file adds ".", ".knotspan-<pid>-XXXXXX" and the extension to its name.
constexpr std::size_t kTemporaryOverhead = 1 + 10 + 10 + 1 + 6;

// What keeps `given` from taking outputs as a folder, or "".
std::string folder_problem(const std::string& given) {
  if (given.empty()) return "is empty: give a folder";
  const std::string dir = strip_trailing_slashes(given);
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) return "exists and is not a folder";
    if (::access(dir.c_str(), W_OK | X_OK) != 0) return std::string("is not writable (") + std::strerror(errno) + ")";
    return "";
  }
  if (errno != ENOENT && errno != ENOTDIR) return std::strerror(errno);
  fs::path ancestor = parent_of(dir);
  while (::stat(ancestor.c_str(), &st) != 0) {
    if (errno != ENOENT && errno != ENOTDIR) return std::strerror(errno);
    ancestor = parent_of(ancestor);
  }
  if (!S_ISDIR(st.st_mode)) return "cannot be created: " + ancestor.string() + " is a file, not a folder";
  if (::access(ancestor.c_str(), W_OK | X_OK) != 0)
    return "cannot be created: " + ancestor.string() + " is not writable (" + std::strerror(errno) + ")";
  return "";
}

}  // namespace

void check_output_folder(const std::string& dir, const std::string& field) {
  const std::string problem = folder_problem(dir);
  if (!problem.empty()) throw_input_error(dir.empty() ? "" : dir, field, problem);
}

void check_output_file(const std::string& path, const std::string& field) {
  if (path.empty()) throw_input_error("", field, "is empty: give a file name");
  const fs::path p(path);
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..") throw_input_error(path, field, "names a folder, not a file");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw_input_error(path, field, "is a folder, not a file");
    if (!S_ISREG(st.st_mode)) throw_input_error(path, field, "exists and is not a regular file");
  } else if (errno != ENOENT && errno != ENOTDIR) {
    throw_input_error(path, field, std::strerror(errno));
  }
  const std::size_t longest = NAME_MAX - kTemporaryOverhead - p.extension().string().size();
  if (name.size() > longest)
    throw_input_error(path, field, "the file name is too long (at most " + std::to_string(longest) +
                                       " characters here)");
  const std::string folder = parent_of(p).string();
  const std::string problem = folder_problem(folder);
  if (!problem.empty()) throw_input_error(path, field, "its folder " + folder + " " + problem);
}

OutputFolder::OutputFolder(const std::string& dir, const std::string& field)
    : dir_(strip_trailing_slashes(dir)), field_(field) {
  check_output_folder(dir, field);
  try {
    create_missing_folders();
    lock();
  } catch (...) {
    if (lock_fd_ >= 0) {
      ::unlink(path(kOutputLockFile).c_str());
      ::close(lock_fd_);
    }
    for (auto it = created_.rbegin(); it != created_.rend(); ++it) ::rmdir(it->first.c_str());
    throw;
  }
  remove_stale_temporaries();
}

OutputFolder::~OutputFolder() {
  staged_.clear();  // removes the temporaries not committed
  if (lock_fd_ >= 0) {
    // Unlinked before it is unlocked: a run that opened this file meanwhile sees, once it has the lock, that
    // the file is no longer the folder's, and starts over (lock()).
    ::unlink(path(kOutputLockFile).c_str());
    ::close(lock_fd_);
  }
  lock_cleanup_.release();
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) {
    ::rmdir(it->first.c_str());  // fails, as it should, once it holds files
    it->second.release();
  }
}

std::string OutputFolder::path(const std::string& name) const {
  return dir_ + "/" + name;
}

void OutputFolder::create_missing_folders() {
  std::vector<std::string> missing;
  struct stat st {};
  for (fs::path p = dir_; ::stat(p.c_str(), &st) != 0; p = parent_of(p)) missing.push_back(p.string());
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) == 0) {
      created_.emplace_back(*it, InterruptCleanup::remove_empty_folder(*it));
    } else if (errno != EEXIST) {
      throw_path_error(dir_, field_, "cannot create the folder " + *it, errno);
    }
  }
}

void OutputFolder::lock() {
  const std::string lock_path = path(kOutputLockFile);
  for (int attempt = 0;; ++attempt) {
    if (attempt == 20)
      throw_input_error(dir_, field_, "cannot take its lock " + lock_path + ": other runs keep replacing it");
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0 && errno == ENOENT) {  // the folder went away meanwhile (another run removed its own)
      create_missing_folders();
      continue;
    }
    if (fd < 0) throw_path_error(dir_, field_, "cannot create files in the folder", errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      char text[32] = {};
      const ssize_t n = ::pread(fd, text, sizeof(text) - 1, 0);
      ::close(fd);
      if (error != EWOULDBLOCK) throw_path_error(dir_, field_, "cannot lock " + lock_path, error);
      const long pid = n > 0 ? std::strtol(text, nullptr, 10) : 0;
      throw_input_error(dir_, field_,
                        "is in use by another knotspan run" +
                            (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                            ": two runs into one folder would mix their files; wait for it to end or choose "
                            "another folder");
    }
    struct stat held {}, named {};
    if (::fstat(fd, &held) != 0 || ::stat(lock_path.c_str(), &named) != 0 || held.st_ino != named.st_ino ||
        held.st_dev != named.st_dev) {
      ::close(fd);  // the holder before us removed this file as it let go: take the current one
      continue;
    }
    lock_fd_ = fd;
    lock_cleanup_ = InterruptCleanup::remove_file(lock_path);
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size()))
      throw_output_error(lock_path, errno);
    return;
  }
}

void OutputFolder::remove_stale_temporaries() {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir_, ec)) {
    long pid = 0;
    const std::string name = e.path().filename().string();
    if (!is_temporary_name(name, &pid) || pid == ::getpid()) continue;
    // A live writer may be a library call that took no lock (Python's render): only the dead ones' go.
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) ::unlink(e.path().c_str());
  }
}

StagedFile& OutputFolder::stage(const std::string& name, bool verdict) {
  if (name.empty() || name.find('/') != std::string::npos || staged(name))
    throw std::logic_error("OutputFolder::stage: bad or repeated name '" + name + "'");
  staged_.push_back({std::make_unique<StagedFile>(path(name)), name, verdict});
  return *staged_.back().file;
}

bool OutputFolder::staged(const std::string& name) const {
  for (const Staged& s : staged_)
    if (s.name == name) return true;
  return false;
}

std::vector<std::string> OutputFolder::commit(const std::vector<std::string>& replaces) {
  for (Staged& s : staged_) s.file->close();  // a full disk shows here at the latest: nothing changed yet
  std::vector<std::string> removed, paths;
  try {
    auto remove = [&](const std::string& name) {
      const std::string p = path(name);
      struct stat st {};
      if (::lstat(p.c_str(), &st) != 0 || S_ISDIR(st.st_mode)) return;  // absent, or not a file of ours
      if (::unlink(p.c_str()) != 0 && errno != ENOENT)
        throw OutputError("cannot remove the older " + p + ": " + std::strerror(errno));
      removed.push_back(name);
    };
    for (const Staged& s : staged_)
      if (s.verdict) remove(s.name);
    for (const std::string& name : replaces)
      if (!staged(name)) remove(name);
    for (bool verdicts : {false, true})
      for (Staged& s : staged_)
        if (s.verdict == verdicts) {
          s.file->commit();
          paths.push_back(s.file->path());
        }
  } catch (const OutputError& e) {
    if (removed.empty() && paths.empty()) throw;
    auto list = [](const std::vector<std::string>& v) {
      std::string s;
      for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
      return s;
    };
    throw OutputError(std::string(e.what()) + "; the folder changed before that (removed: " +
                          (removed.empty() ? "none" : list(removed)) + "; in place: " +
                          (paths.empty() ? "none" : list(paths)) + "; no new verdict)",
                      false);
  }
  return paths;
}

}  // namespace knotspan
