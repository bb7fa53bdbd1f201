#pragma once
// One run per output folder: a run holds an exclusive flock(2) on
// FOLDER/.mps.lock for its whole life, with its process id written in the
// file. A second run into the same folder is refused, naming the holder. The
// kernel releases the lock when the holder exits in any way (SIGKILL, OOM, a
// crash), so a stale lock file never blocks a restart.

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "mps/core/error.hpp"

namespace mps::harness {

class OutputLock {
 public:
  explicit OutputLock(const std::filesystem::path& folder) : path_(folder / ".mps.lock") {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InvalidArgument("cannot create the lock file " + path_.string() + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      std::string holder = "another process";
      std::ifstream f(path_);
      long pid = 0;
      if (f >> pid && pid > 0) holder = "process " + std::to_string(pid);
      ::close(fd_);
      fd_ = -1;
      throw InvalidArgument("output folder " + path_.parent_path().string() + " is in use by " + holder + " (lock " +
                            path_.string() + "); wait for that run to end or choose another --out");
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd_, 0) != 0 || ::write(fd_, pid.data(), pid.size()) != static_cast<ssize_t>(pid.size()))
      throw InvalidArgument("cannot write the lock file " + path_.string() + ": " + std::strerror(errno));
  }
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock; the file stays (removing it would race a waiting run)
  }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace mps::harness
