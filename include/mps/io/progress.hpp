#pragma once
// A progress line on stderr for long runs, at most once per wall-clock second:
// simulated time, step, dt, particles, throughput and an ETA.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace mps::io {

class Progress {
 public:
  explicit Progress(double end_time, double min_interval_s = 1.0, std::FILE* out = stderr)
      : end_(end_time), min_interval_(min_interval_s), out_(out), start_(clock::now()), last_(start_) {}

  /// Prints if at least min_interval_s passed since the last line (or `force`).
  /// `extra` is appended to the line (e.g. linear-solver iterations).
  void update(double t, long step, double dt, std::size_t particles, bool force = false, const std::string& extra = {}) {
    const auto now = clock::now();
    if (!force && std::chrono::duration<double>(now - last_).count() < min_interval_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double fraction = end_ > 0 ? t / end_ : 1.0;
    const double eta = fraction > 0 ? std::max(0.0, elapsed * (1.0 - fraction) / fraction) : 0.0;  // never "-0 s"
    const double rate = elapsed > 0 ? double(particles) * double(step) / elapsed : 0.0;
    std::fprintf(out_, "t = %.4f / %.4f s  step %ld  dt = %.3e s  N = %zu  %.2f M particle-steps/s  ETA %.0f s%s%s\n", t,
                 end_, step, dt, particles, rate * 1e-6, eta, extra.empty() ? "" : "  ", extra.c_str());
    std::fflush(out_);
  }

 private:
  using clock = std::chrono::steady_clock;
  double end_, min_interval_;
  std::FILE* out_;
  clock::time_point start_, last_;
};

}  // namespace mps::io
