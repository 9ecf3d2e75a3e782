#include "output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "touchdown/core/error.h"

namespace touchdown::cli {
namespace {

namespace fs = std::filesystem;

std::string Reason(int err) {
  if (err == EISDIR) return "a directory is in the way (Is a directory)";
  return std::strerror(err);
}

// Writes all of `content` to fd; errno-style error code or 0.
int WriteAll(int fd, const std::string& content) {
  const char* p = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    p += n;
    left -= static_cast<size_t>(n);
  }
  return 0;
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const fs::path target(path);
  std::string tmp_name(1, '.');  // (not "." + string: GCC 12 warns falsely, -Wrestrict)
  tmp_name += target.filename().string();
  tmp_name += ".tmp.";
  tmp_name += std::to_string(::getpid());
  const fs::path tmp = target.parent_path() / tmp_name;
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError("cannot write " + path + ": " + Reason(errno));
  int err = WriteAll(fd, content);
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0) {
    struct stat st;
    if (::lstat(target.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      err = EISDIR;
    else if (::rename(tmp.c_str(), target.c_str()) != 0)
      err = errno;
  }
  if (err != 0) {
    ::unlink(tmp.c_str());
    throw OutputError("cannot write " + path + ": " + Reason(err));
  }
}

OutputDir::OutputDir(std::string dir) : dir_(std::move(dir)) {
  if (dir_.empty())
    throw touchdown::InputError("-o/--output: expected a directory path, found an empty string");
  std::error_code ec;
  const fs::file_status st = fs::status(dir_, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw touchdown::InputError("-o/--output: expected a directory, found a file: " + dir_);
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_, ec))
    throw OutputError("cannot create output directory " + dir_ + ": " +
                      (ec ? ec.message() : std::string("not a directory")));
  if (::access(dir_.c_str(), W_OK | X_OK) != 0)
    throw OutputError("cannot write to output directory " + dir_ + ": " + Reason(errno));
}

std::string OutputDir::Path(const std::string& name) const {
  return (fs::path(dir_) / name).string();
}

void OutputDir::RemoveStale(const std::vector<std::string>& names) const {
  for (const std::string& name : names) {
    const std::string p = Path(name);
    struct stat st;
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno == ENOENT) continue;
      throw OutputError("cannot remove the previous run's " + p + ": " + Reason(errno));
    }
    if (S_ISDIR(st.st_mode))
      throw OutputError("cannot write " + p +
                        ": a directory is in the way (remove it or choose "
                        "another -o directory)");
    if (::unlink(p.c_str()) != 0)
      throw OutputError("cannot remove the previous run's " + p + ": " + Reason(errno));
  }
}

void OutputDir::WriteFile(const std::string& name, const std::string& content) const {
  WriteFileAtomically(Path(name), content);
}

void OutputDir::WriteJson(const std::string& name, const nlohmann::json& j) const {
  WriteFile(name, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

void OutputDir::WriteJson(const std::string& name, const nlohmann::ordered_json& j) const {
  WriteFile(name, j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
}

void CheckStdout() {
  errno = 0;
  std::cout.flush();
  const bool bad = std::fflush(stdout) != 0 || std::ferror(stdout) || std::cout.fail();
  const int err = errno;
  std::fflush(stderr);
  if (bad) {
    std::clearerr(stdout);
    throw OutputError(std::string("cannot write to standard output: ") +
                      (err ? std::strerror(err) : "write error"));
  }
}

}  // namespace touchdown::cli
