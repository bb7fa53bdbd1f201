#pragma once
// Files that appear complete or not at all: written under a temporary name in
// the same folder, then renamed over the target (rename is atomic on POSIX).

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "mps/core/error.hpp"

namespace mps::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target, std::ios::openmode mode = std::ios::out)
      : target_(std::move(target)), temp_(target_.string() + ".part") {
    out_.open(temp_, mode | std::ios::trunc);
    if (!out_) throw InvalidArgument("cannot write file " + temp_.string() + ": check that the folder exists and is writable");
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (!committed_) {
      out_.close();
      std::error_code ec;
      std::filesystem::remove(temp_, ec);
    }
  }

  std::ofstream& stream() noexcept { return out_; }

  /// Flushes, closes and renames the file into place.
  void commit() {
    out_.flush();
    const bool ok = static_cast<bool>(out_);
    out_.close();
    if (!ok) throw std::runtime_error("write failed for " + temp_.string() + " (disk full?)");
    std::filesystem::rename(temp_, target_);
    committed_ = true;
  }

 private:
  std::filesystem::path target_, temp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace mps::io
