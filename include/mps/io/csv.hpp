#pragma once
// Probe tables as CSV: one header row (SI units in the column names, first
// column t_s), then one row per sample, full precision. Rows are flushed as
// they are written; the file keeps a ".part" suffix until close() so a
// crashed run never leaves a file that looks complete.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "mps/core/error.hpp"

namespace mps::io {

class CsvWriter {
 public:
  /// Starts the file. With `resume_until`, the rows of an existing file at
  /// `path` whose first column is <= resume_until are kept (a restarted run
  /// continues its probes); its header must match.
  CsvWriter(std::filesystem::path path, std::vector<std::string> columns, double resume_until = -1)
      : path_(std::move(path)), temp_(path_.string() + ".part"), columns_(std::move(columns)) {
    if (columns_.empty()) throw InvalidArgument("CsvWriter: no columns");
    std::vector<std::string> kept;
    std::string header;
    for (std::size_t c = 0; c < columns_.size(); ++c) header += (c ? "," : "") + columns_[c];
    if (resume_until >= 0) {
      std::ifstream old(path_);
      std::string line;
      if (old && std::getline(old, line)) {
        if (line != header) throw InvalidArgument("cannot resume " + path_.string() + ": its columns differ");
        while (std::getline(old, line))
          if (!line.empty() && std::stod(line.substr(0, line.find(','))) <= resume_until * (1 + 1e-8) + 1e-12)
            kept.push_back(line);  // times are printed with 10 digits
      }
    }
    out_.open(temp_, std::ios::out | std::ios::trunc);
    if (!out_) throw InvalidArgument("cannot write file " + temp_.string() + ": check that the folder exists and is writable");
    out_ << header << '\n';
    for (const auto& l : kept) out_ << l << '\n';
    rows_ = kept.size();
  }
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter() {
    try {
      close();
    } catch (...) {
    }
  }

  [[nodiscard]] const std::vector<std::string>& columns() const noexcept { return columns_; }

  void row(const std::vector<double>& values) {
    if (values.size() != columns_.size())
      throw InvalidArgument("CsvWriter: row has " + std::to_string(values.size()) + " values for " +
                            std::to_string(columns_.size()) + " columns");
    char buf[32];
    for (std::size_t c = 0; c < values.size(); ++c) {
      std::snprintf(buf, sizeof buf, "%.10g", values[c]);
      out_ << (c ? "," : "") << buf;
    }
    out_ << '\n';
    out_.flush();
    ++rows_;
  }

  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }

  /// Completes the file: renames it from ".part" to its name.
  void close() {
    if (!out_.is_open()) return;
    out_.close();
    std::filesystem::rename(temp_, path_);
  }

 private:
  std::filesystem::path path_, temp_;
  std::vector<std::string> columns_;
  std::ofstream out_;
  std::size_t rows_ = 0;
};

}  // namespace mps::io
