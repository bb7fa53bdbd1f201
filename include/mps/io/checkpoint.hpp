#pragma once
// Checkpoint files: the full solver state in one versioned binary file, so a
// run can be resumed bit-identically (same thread count).
//
// Layout (little-endian, version 1):
//   "MPSCKPT1" | u32 version | u32 D | u32 sizeof(S) | u64 N | u64 moving walls
//   | f64 time | i64 step | f64 dt | i64 list builds | i64 reorders
//   | 6 x f64 key parameters (l0, re/l0, rho0, c0, C, beta)
//   | walls: D x f64 velocity, f64 start, f64 stop
//   | x, u (D x N f64) | p, n, nu_t (N f64) | kind, motion (N u8) | id (N i64)
//   | x at the last neighbour-list build (D x N f64)
//   | u64 FNV-1a checksum of everything before it.
// The neighbour list is rebuilt on restore from the saved build positions,
// which reproduces it exactly. Files are written under a temporary name and
// renamed when complete. A truncated, corrupted or wrong-version file is
// refused with a message saying which.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mps/core/error.hpp"
#include "mps/io/atomic_file.hpp"

namespace mps::io {

inline constexpr char checkpoint_magic[8] = {'M', 'P', 'S', 'C', 'K', 'P', 'T', '1'};
inline constexpr std::uint32_t checkpoint_version = 1;

namespace detail {
inline std::uint64_t fnv1a(const char* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    const auto* b = reinterpret_cast<const char*>(&v);
    buf.insert(buf.end(), b, b + sizeof(T));
  }
  void put_bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const char*>(p);
    buf.insert(buf.end(), b, b + n);
  }
  std::vector<char> buf;
};

class Reader {
 public:
  Reader(const std::vector<char>& b, std::string file) : buf_(b), file_(std::move(file)) {}
  template <class T>
  T get() {
    T v;
    get_bytes(&v, sizeof(T));
    return v;
  }
  void get_bytes(void* p, std::size_t n) {
    if (pos_ + n > buf_.size()) throw InvalidArgument("checkpoint " + file_ + " is truncated (" +
                                                       std::to_string(buf_.size()) + " bytes)");
    std::memcpy(p, buf_.data() + pos_, n);
    pos_ += n;
  }
  [[nodiscard]] std::size_t position() const noexcept { return pos_; }

 private:
  const std::vector<char>& buf_;
  std::string file_;
  std::size_t pos_ = 0;
};
}  // namespace detail

/// Writes the state of a solver (solver::State) atomically to `path`.
template <class St>
void write_checkpoint(const std::filesystem::path& path, const St& s) {
  constexpr int D = St::D;
  using S = typename St::S;
  const auto& P = s.particles;
  const auto n = static_cast<std::uint64_t>(P.size());
  detail::Writer w;
  w.put_bytes(checkpoint_magic, sizeof checkpoint_magic);
  w.put(checkpoint_version);
  w.put(std::uint32_t(D));
  w.put(std::uint32_t(sizeof(S)));
  w.put(n);
  w.put(std::uint64_t(s.moving_walls.size()));
  w.put(double(s.time));
  w.put(std::int64_t(s.step));
  w.put(double(s.dt));
  w.put(std::int64_t(s.list_builds));
  w.put(std::int64_t(s.reorders));
  for (double v : {double(s.params.spacing), double(s.params.re_over_l0), double(s.params.density),
                   double(s.params.sound_speed), double(s.params.courant), double(s.params.beta)})
    w.put(v);
  for (const auto& m : s.moving_walls) {
    for (int d = 0; d < D; ++d) w.put(double(m.velocity[d]));
    w.put(double(m.start));
    w.put(double(m.stop));
  }
  w.put_bytes(P.x.data(), sizeof(S) * D * n);
  w.put_bytes(P.u.data(), sizeof(S) * D * n);
  w.put_bytes(P.p.data(), sizeof(S) * n);
  w.put_bytes(P.n.data(), sizeof(S) * n);
  w.put_bytes(s.nu_t.data(), sizeof(S) * n);
  w.put_bytes(P.kind.data(), n);
  w.put_bytes(P.motion.data(), n);
  w.put_bytes(P.id.data(), sizeof(std::int64_t) * n);
  w.put_bytes(s.x_at_list.data(), sizeof(S) * D * n);
  w.put(detail::fnv1a(w.buf.data(), w.buf.size()));
  AtomicFile f(path, std::ios::out | std::ios::binary);
  f.stream().write(w.buf.data(), static_cast<std::streamsize>(w.buf.size()));
  f.commit();
}

/// Loads a checkpoint into `s` (built with the same case and parameters).
template <class St>
void read_checkpoint(const std::filesystem::path& path, St& s) {
  constexpr int D = St::D;
  using S = typename St::S;
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidArgument("--restart: cannot open checkpoint " + file);
  std::vector<char> buf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  detail::Reader r(buf, file);
  char magic[8];
  r.get_bytes(magic, sizeof magic);
  if (std::memcmp(magic, checkpoint_magic, 7) != 0) throw InvalidArgument("checkpoint " + file + " is not an mps checkpoint");
  const auto version = r.get<std::uint32_t>();
  if (version != checkpoint_version || magic[7] != checkpoint_magic[7])
    throw InvalidArgument("checkpoint " + file + " has version " + std::to_string(version) + "; this build reads version " +
                          std::to_string(checkpoint_version));
  if (buf.size() < sizeof(std::uint64_t) + r.position()) throw InvalidArgument("checkpoint " + file + " is truncated");
  std::uint64_t stored;
  std::memcpy(&stored, buf.data() + buf.size() - sizeof stored, sizeof stored);
  const auto dim = r.get<std::uint32_t>(), bytes = r.get<std::uint32_t>();
  const auto n = r.get<std::uint64_t>(), walls = r.get<std::uint64_t>();
  if (dim != D || bytes != sizeof(S))
    throw InvalidArgument("checkpoint " + file + " holds a " + std::to_string(dim) + "D state of " + std::to_string(bytes) +
                          "-byte scalars; this run is " + std::to_string(D) + "D with " + std::to_string(sizeof(S)));
  const std::size_t expected = r.position() + 5 * 8 + 6 * 8 + walls * (D + 2) * 8 + n * (3 * D * sizeof(S) + 3 * sizeof(S) + 2 + 8) + 8;
  if (buf.size() < expected)
    throw InvalidArgument("checkpoint " + file + " is truncated (" + std::to_string(buf.size()) + " of " +
                          std::to_string(expected) + " bytes)");
  if (buf.size() != expected || detail::fnv1a(buf.data(), buf.size() - 8) != stored)
    throw InvalidArgument("checkpoint " + file + " is corrupted (checksum mismatch)");
  if (n != s.particles.size() || walls != s.moving_walls.size())
    throw InvalidArgument("checkpoint " + file + " holds " + std::to_string(n) + " particles and " + std::to_string(walls) +
                          " moving walls; this case has " + std::to_string(s.particles.size()) + " and " +
                          std::to_string(s.moving_walls.size()) + ": restart with the flags of the original run");
  const double time = r.get<double>();
  const auto step = r.get<std::int64_t>();
  const double dt = r.get<double>();
  const auto builds = r.get<std::int64_t>(), reorders = r.get<std::int64_t>();
  const char* names[6] = {"spacing", "re/l0", "density", "sound speed", "Courant number", "beta"};
  const double now[6] = {double(s.params.spacing), double(s.params.re_over_l0), double(s.params.density),
                         double(s.params.sound_speed), double(s.params.courant), double(s.params.beta)};
  for (int k = 0; k < 6; ++k) {
    const double v = r.get<double>();
    if (v != now[k]) {
      std::ostringstream m;
      m << "checkpoint " << file << " was written with " << names[k] << " = " << v << ", this run has " << now[k]
        << ": restart with the parameters of the original run";
      throw InvalidArgument(m.str());
    }
  }
  for (auto& m : s.moving_walls) {
    for (int d = 0; d < D; ++d) m.velocity[d] = S(r.get<double>());
    m.start = S(r.get<double>());
    m.stop = S(r.get<double>());
  }
  auto& P = s.particles;
  r.get_bytes(P.x.data(), sizeof(S) * D * n);
  r.get_bytes(P.u.data(), sizeof(S) * D * n);
  r.get_bytes(P.p.data(), sizeof(S) * n);
  r.get_bytes(P.n.data(), sizeof(S) * n);
  r.get_bytes(s.nu_t.data(), sizeof(S) * n);
  r.get_bytes(P.kind.data(), n);
  r.get_bytes(P.motion.data(), n);
  r.get_bytes(P.id.data(), sizeof(std::int64_t) * n);
  s.x_at_list.resize(D, static_cast<Eigen::Index>(n));
  r.get_bytes(s.x_at_list.data(), sizeof(S) * D * n);
  s.time = S(time);
  s.step = long(step);
  s.dt = S(dt);
  s.list_builds = long(builds);
  s.reorders = long(reorders);
  s.rebuild_list_at_saved_positions();
}

}  // namespace mps::io
