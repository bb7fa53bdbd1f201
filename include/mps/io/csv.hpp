#pragma once
// Probe tables as CSV: one header row (SI units in the column names, first
// column t_s), then one row per sample, full precision.
//
// Crash safety: rows are appended to the file under its own name and flushed
// one by one, so a hard kill (SIGKILL, OOM, power cut) loses at most the row
// being written. Whether a run finished is recorded in run.json, not in the
// name of this file. A restarted run keeps the complete rows up to its
// checkpoint's time, drops the rest (a partial last line included) and
// appends again; the kept rows are first rewritten atomically (temporary file
// + rename), so a kill during the restart itself loses nothing either. A
// failed write (a full disk, a file-size limit) throws, naming the file.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "mps/core/error.hpp"
#include "mps/io/atomic_file.hpp"

namespace mps::io {

class CsvWriter {
 public:
  /// Starts the file. With `resume_until` >= 0, the rows of an existing file
  /// at `path` whose first column is <= resume_until are kept (a restarted
  /// run continues its table); its header must match.
  CsvWriter(std::filesystem::path path, std::vector<std::string> columns, double resume_until = -1)
      : path_(std::move(path)), columns_(std::move(columns)) {
    if (columns_.empty()) throw InvalidArgument("CsvWriter: no columns");
    std::string header;
    for (std::size_t c = 0; c < columns_.size(); ++c) header += (c ? "," : "") + columns_[c];
    std::vector<std::string> kept;
    if (resume_until >= 0) {
      std::ifstream old(path_, std::ios::binary);
      std::string text((std::istreambuf_iterator<char>(old)), std::istreambuf_iterator<char>());
      std::size_t pos = 0;
      bool first = true;
      while (pos < text.size()) {
        const auto end = text.find('\n', pos);
        if (end == std::string::npos) {  // a partial last line: written when the run was killed
          ++dropped_;
          break;
        }
        const std::string line = text.substr(pos, end - pos);
        pos = end + 1;
        if (first) {
          first = false;
          if (line != header)
            throw InvalidArgument("cannot resume " + path_.string() + ": its columns differ from this run's");
          continue;
        }
        if (!line.empty() && row_time(line) <= resume_until * (1 + 1e-8) + 1e-12)  // times carry 10 digits
          kept.push_back(line);
        else
          ++dropped_;
      }
    }
    {
      AtomicFile f(path_);
      f.stream() << header << '\n';
      for (const auto& l : kept) f.stream() << l << '\n';
      f.commit();
    }
    out_.open(path_, std::ios::out | std::ios::app);
    if (!out_) throw std::runtime_error("cannot append to " + path_.string());
    rows_ = kept_ = kept.size();
  }
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  [[nodiscard]] const std::vector<std::string>& columns() const noexcept { return columns_; }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

  /// Appends one row and flushes it to the file.
  void row(const std::vector<double>& values) {
    if (values.size() != columns_.size())
      throw InvalidArgument("CsvWriter: row has " + std::to_string(values.size()) + " values for " +
                            std::to_string(columns_.size()) + " columns");
    std::string line;
    char buf[32];
    for (std::size_t c = 0; c < values.size(); ++c) {
      std::snprintf(buf, sizeof buf, "%.10g", values[c]);
      if (c) line += ',';
      line.append(buf);
    }
    line += '\n';
    out_.write(line.data(), static_cast<std::streamsize>(line.size()));
    out_.flush();
    if (!out_) throw std::runtime_error("write failed for " + path_.string() + " (disk full or file-size limit?)");
    ++rows_;
  }

  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }
  /// Rows kept from an earlier run at a restart, and rows (complete or not) dropped.
  [[nodiscard]] std::size_t kept() const noexcept { return kept_; }
  [[nodiscard]] std::size_t dropped() const noexcept { return dropped_; }

  void close() {
    if (out_.is_open()) out_.close();
  }

 private:
  static double row_time(const std::string& line) {
    try {
      return std::stod(line.substr(0, line.find(',')));
    } catch (...) {
      return 1e300;  // unreadable: dropped
    }
  }
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
  std::size_t rows_ = 0, kept_ = 0, dropped_ = 0;
};

}  // namespace mps::io
