#include "planner/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>

namespace knotspan {

namespace {

constexpr const char* kTemporaryTag = ".knotspan-";

std::string random_suffix() {
  static const std::uint64_t seed = std::random_device{}() ^
                                    static_cast<std::uint64_t>(
                                        std::chrono::steady_clock::now().time_since_epoch().count()) ^
                                    (static_cast<std::uint64_t>(getpid()) << 32);
  static std::atomic<std::uint64_t> counter{0};
  std::uint64_t x = seed + 0x9e3779b97f4a7c15ULL * (counter.fetch_add(1) + 1);  // splitmix64
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  x ^= x >> 31;
  static const char alphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::string s(6, 'a');
  for (char& c : s) {
    c = alphabet[x % 62];
    x /= 62;
  }
  return s;
}

}  // namespace

void throw_output_error(const std::string& path, int error) {
  throw OutputError("cannot write " + path + ": " + std::strerror(error));
}

bool is_temporary_name(const std::string& name, long* pid) {
  const std::size_t tag = name.rfind(kTemporaryTag);
  if (name.empty() || name[0] != '.' || tag == std::string::npos) return false;
  const std::size_t digits = tag + std::strlen(kTemporaryTag);
  std::size_t end = digits;
  while (end < name.size() && name[end] >= '0' && name[end] <= '9') ++end;
  // <pid>-<6 characters>, then the extension of the final name (if any).
  if (end == digits || end > digits + 18 || end + 7 > name.size() || name[end] != '-') return false;
  if (end + 7 < name.size() && name[end + 7] != '.') return false;
  if (pid) *pid = std::stol(name.substr(digits, end - digits));
  return true;
}

StagedFile::StagedFile(const std::string& path) : path_(path) {
  const std::filesystem::path p(path);
  const std::string name = p.filename().string();
  const std::string prefix = (p.has_parent_path() ? p.parent_path().string() + "/" : std::string()) + "." +
                             name + kTemporaryTag + std::to_string(getpid()) + "-";
  const std::string extension = p.extension().string();
  for (int attempt = 0; fd_ < 0; ++attempt) {
    temp_ = prefix + random_suffix() + extension;
    cleanup_ = InterruptCleanup::remove_file(temp_);
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0) {
      const int error = errno;
      cleanup_.release();
      if (error != EEXIST || attempt == 100) throw_output_error(path_, error);
    }
  }
}

StagedFile::~StagedFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(temp_.c_str());
}

void StagedFile::write(const std::string& bytes) {
  if (fd_ < 0) throw OutputError("cannot write " + path_ + ": already closed");
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw_output_error(path_, errno);
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void StagedFile::close(bool sync) {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  // A full disk can surface only here (delayed allocation, NFS), so both results count.
  const bool synced = !sync || ::fsync(fd) == 0;
  const int sync_error = errno;
  const bool closed = ::close(fd) == 0;
  if (!synced) throw_output_error(path_, sync_error);
  if (!closed) throw_output_error(path_, errno);
}

long long StagedFile::size() const {
  struct stat st {};
  const int rc = fd_ >= 0 ? ::fstat(fd_, &st) : ::stat(temp_.c_str(), &st);
  return rc == 0 ? static_cast<long long>(st.st_size) : -1;
}

void StagedFile::commit() {
  if (committed_) return;
  close();
  if (::rename(temp_.c_str(), path_.c_str()) != 0) throw_output_error(path_, errno);
  committed_ = true;
  cleanup_.release();
}

void write_file_atomically(const std::string& path, const std::string& text) {
  StagedFile file(path);
  file.write(text);
  file.commit();
}

}  // namespace knotspan
