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
  /// A run from (start_time, start_step) to end_time: a resumed run's
  /// throughput and ETA count only what this process ran.
  explicit Progress(double end_time, double start_time = 0, long start_step = 0, double min_interval_s = 1.0,
                    std::FILE* out = stderr)
      : end_(end_time), t0_(start_time), step0_(start_step), min_interval_(min_interval_s), out_(out),
        start_(clock::now()), last_(start_) {}

  /// Prints if at least min_interval_s passed since the last line (or `force`).
  /// `extra` is appended to the line (e.g. linear-solver iterations).
  void update(double t, long step, double dt, std::size_t particles, bool force = false, const std::string& extra = {}) {
    const auto now = clock::now();
    if (!force && std::chrono::duration<double>(now - last_).count() < min_interval_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double done = t - t0_;  // simulated time covered by this process [s]
    const double eta = done > 0 ? std::max(0.0, elapsed * (end_ - t) / done) : 0.0;  // never "-0 s"
    const double rate = elapsed > 0 ? double(particles) * double(step - step0_) / elapsed : 0.0;
    std::fprintf(out_, "t = %.4f / %.4f s  step %ld  dt = %.3e s  N = %zu  %.2f M particle-steps/s  ETA %.0f s%s%s\n", t,
                 end_, step, dt, particles, rate * 1e-6, eta, extra.empty() ? "" : "  ", extra.c_str());
    std::fflush(out_);
  }

 private:
  using clock = std::chrono::steady_clock;
  double end_, t0_;
  long step0_;
  double min_interval_;
  std::FILE* out_;
  clock::time_point start_, last_;
};

}  // namespace mps::io
