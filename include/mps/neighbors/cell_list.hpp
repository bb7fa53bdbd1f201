#pragma once
// Cell-linked list for fixed-radius neighbour search.
//
// The box [lo, hi] is cut into cells of edge search_size / m (m = the
// subdivisions, 1 by default); a counting sort puts the particles of each
// cell next to each other (CSR: cell_start + sorted indices), so the
// neighbours of a particle within search_size lie in the (2m + 1)^D cells
// around its own. Rebuilt from scratch every time positions change enough, in
// O(N). In row-major cell order the cells of one stencil row are contiguous
// in the sorted array, so each row is a single range (3 in 2D, 9 in 3D for
// m = 1). With m >= 2 each row is also cut to what the particle's sphere
// reaches: a row whose gap to the particle across y (and z) is at least the
// radius is skipped, and its end cells along x are dropped while their gap
// is. In 3D, m = 2 tests 10.5 radius^3 of cells per particle against the 27
// of m = 1 (the sphere is 4.2; 98 against 250 candidates at 2.1 l0), in 22 rows
// instead of 9: fewer candidates at the price of more rows, which pays once a
// half-cell holds a few particles (radius >= 3 l0; the Verlet list chooses).
// With m = 1 the 3^D cells are searched whole (cutting their corners cost
// more than it saved), over a copy of the coordinates in cell order, so that
// the distances to a row's candidates vectorise.
//
// A point outside the box is an error (InvalidArgument naming the point),
// never silently dropped or clamped into an edge cell.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "mps/core/error.hpp"
#include "mps/neighbors/concept.hpp"
#include "mps/neighbors/neighbor_list.hpp"

namespace mps::neighbors {

template <int D, std::floating_point S = double>
  requires Dimension<D>
class CellList {
 public:
  using Point = Vec<D, S>;
  static constexpr std::string_view name = "cell list (counting sort, CSR)";

  /// A grid over the closed box [lo, hi] for searches within `search_size`
  /// (neighbor_list's radius may not exceed it): cells of edge at least
  /// search_size / subdivisions.
  CellList(const Point& lo, const Point& hi, S search_size, int subdivisions = 1)
      : lo_(lo), hi_(hi), m_(subdivisions), search_(search_size) {
    if (!(search_size > S(0)) || !std::isfinite(search_size))
      throw InvalidArgument("CellList: search size must be finite and > 0 m");
    if (subdivisions < 1 || subdivisions > max_subdivisions)
      throw InvalidArgument("CellList: subdivisions must be in [1, " + std::to_string(max_subdivisions) + "]");
    h_ = search_size / S(subdivisions);
    S extent = h_;
    std::size_t total = 1;
    for (int d = 0; d < D; ++d) {
      if (!(hi[d] >= lo[d]) || !std::isfinite(lo[d]) || !std::isfinite(hi[d]))
        throw InvalidArgument("CellList: box must satisfy lo <= hi with finite bounds");
      const double cells = std::max(1.0, std::ceil(static_cast<double>((hi[d] - lo[d]) / h_)));
      if (cells > 1e8) throw InvalidArgument("CellList: more than 1e8 cells along one axis; enlarge the cell size");
      dims_[d] = static_cast<Index>(cells);
      total *= dims_[d];
      extent = std::max({extent, std::abs(lo[d]), std::abs(hi[d])});
    }
    if (total > std::numeric_limits<Index>::max() / 2)
      throw InvalidArgument("CellList: too many cells for 32-bit indices; enlarge the cell size or shrink the box");
    cell_start_.assign(total + 1, 0);
    inv_h_ = S(1) / h_;
    // Gaps are shrunk by this much before they cut a row: many times the
    // rounding of a coordinate, so a row is never cut short by round-off in
    // the cell bounds (the exact distance test decides).
    margin_ = S(64) * std::numeric_limits<S>::epsilon() * extent;
  }

  /// Edge of a cell [m] (the search size / subdivisions).
  [[nodiscard]] S cell_size() const noexcept { return h_; }
  /// Largest radius neighbor_list accepts [m].
  [[nodiscard]] S search_size() const noexcept { return search_; }
  [[nodiscard]] int subdivisions() const noexcept { return m_; }
  [[nodiscard]] const std::array<Index, D>& dims() const noexcept { return dims_; }
  [[nodiscard]] std::size_t cell_count() const noexcept { return cell_start_.size() - 1; }
  [[nodiscard]] const Point& lo() const noexcept { return lo_; }
  [[nodiscard]] const Point& hi() const noexcept { return hi_; }

  /// Whether p lies in the closed box.
  [[nodiscard]] bool contains(const Point& p) const noexcept {
    for (int d = 0; d < D; ++d)
      if (!(p[d] >= lo_[d] && p[d] <= hi_[d])) return false;
    return true;
  }

  /// Sorts the points into cells. Throws InvalidArgument for a point outside the box.
  void build(const VecField<D, S>& x) {
    const auto n = static_cast<std::size_t>(x.cols());
    if (n >= std::numeric_limits<Index>::max()) throw InvalidArgument("CellList: too many points for 32-bit indices");
    cell_of_.resize(n);
    sorted_.resize(n);
    rank_.resize(m_ == 1 ? n : 0);
    std::ptrdiff_t bad = -1;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
      const Point p = x.col(i);
      if (!contains(p)) {
#pragma omp critical(mps_cell_list_bad)
        if (bad < 0 || i < bad) bad = i;
        cell_of_[static_cast<std::size_t>(i)] = 0;
        continue;
      }
      cell_of_[static_cast<std::size_t>(i)] = cell_index(p);
    }
    if (bad >= 0) {
      std::ostringstream msg;
      msg << "CellList: point " << bad << " at (" << x.col(bad).transpose() << ") m is outside the search box [("
          << lo_.transpose() << "), (" << hi_.transpose() << ")] m";
      throw InvalidArgument(msg.str());
    }
    // Counting sort by cell (stable: within a cell, increasing particle index).
    std::fill(cell_start_.begin(), cell_start_.end(), 0);
    for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
    for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c) cell_start_[c + 1] += cell_start_[c];
    cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
    const bool ranked = m_ == 1;  // where each particle stands: its own place in its stencil (neighbor_list)
    for (std::size_t i = 0; i < n; ++i) {
      const Index k = cursor_[cell_of_[i]]++;
      sorted_[k] = static_cast<Index>(i);
      if (ranked) rank_[i] = k;
    }
  }

  /// Particle indices ordered by cell (row-major, x fastest): a permutation
  /// that `Particles::permute` can apply to improve memory locality.
  [[nodiscard]] const std::vector<Index>& cell_order() const noexcept { return sorted_; }

  /// Calls f(begin, end) for each run [begin, end) of cell_order() that holds
  /// the candidates within r (r2 = r^2 <= search_size^2) of the point xi in
  /// cell `c`: one run per stencil row; with m >= 2 only the rows the sphere
  /// reaches, each cut to the cells along x that it reaches.
  template <class F>
  void for_each_range(const Point& xi, Index c, S r2, F&& f) const {
    switch (m_) {  // the same branch for every particle
      case 1: return whole_stencil(c, f);
      case 2: return rows<2>(xi, c, r2, f);
      case 3: return rows<3>(xi, c, r2, f);
      default: return rows<4>(xi, c, r2, f);
    }
  }

  /// Full neighbour list of the points last passed to build(): every j != i
  /// with |x_j - x_i| < radius. radius must not exceed the search size.
  void neighbor_list(const VecField<D, S>& x, S radius, NeighborList& out) {
    if (!(radius > S(0)) || radius > search_)
      throw InvalidArgument("CellList::neighbor_list: radius must be in (0, search size]");
    const auto n = static_cast<std::size_t>(x.cols());
    if (n != cell_of_.size()) throw InvalidArgument("CellList::neighbor_list: positions differ from the last build()");
    out.version = next_version();
    const S r2 = radius * radius;
    // The list `out` held before, if it is one of these n points: its counts
    // size each thread's part of the new one.
    const bool previous = out.offset.size() == n + 1 && out.offset[n] == out.index.size();
    out.offset.resize(n + 1);
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    if (static_cast<int>(spill_.size()) < threads) spill_.resize(static_cast<std::size_t>(threads));
    part_.resize(static_cast<std::size_t>(threads));
    // One pass, the particles cut into one contiguous range per thread. Each
    // thread writes its pairs into its own part of out.index, sized from the
    // previous list's count for the same particles plus a margin (1/16 and
    // 4096 entries), so that one list is held, not a list and per-thread
    // copies; with one thread, or on the first list of these points, the part
    // grows as needed. A thread whose part fills goes on in a buffer of its
    // own, and the parts are then merged into a new list (one allocation,
    // only when the counts grew by more than the margin). Then each part
    // moves down to its place (in thread order: a part only moves towards
    // the front, over space already vacated). The storage keeps 1/16 of room
    // beyond the parts; counts that grow past it, a little at a time, get
    // new storage with room again (the old freed first), not the doubling
    // of std::vector.
    // With one cell per radius (m = 1) the candidates' coordinates are
    // first copied in cell order, one array per axis (D values a particle
    // more held): a stencil row is then three cells of contiguous
    // coordinates, whose distances the compiler vectorises (10^6 points of
    // the benchmark's lattice at 2.1 l0, one thread: build and list in
    // 0.82-0.84 of the time in 3D, 0.97 in 2D). The cut rows of m >= 2 are
    // too short for it to pay (1.1 times the time in 3D at 3.1 l0, 1.45 in
    // 2D at 3.5 l0), so they test each candidate's distance as it comes.
    const bool by_cell = m_ == 1;
    by_cell_.resize(by_cell ? static_cast<std::size_t>(D) * n : 0);
    bool overflow = false, spilled = false;
#pragma omp parallel num_threads(threads)
    {
      int t = 0, nt = 1;
#ifdef _OPENMP
      t = omp_get_thread_num();
      nt = omp_get_num_threads();
#endif
      if (by_cell) {
#pragma omp for schedule(static)
        for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(n); ++k)
          for (int d = 0; d < D; ++d)
            by_cell_[static_cast<std::size_t>(d) * n + static_cast<std::size_t>(k)] =
                x(d, static_cast<Eigen::Index>(sorted_[static_cast<std::size_t>(k)]));
      }
      const auto first = [&](int k) { return n * static_cast<std::size_t>(k) / static_cast<std::size_t>(nt); };
#pragma omp single
      {
        std::size_t start = 0;
        for (int k = 0; k < nt; ++k) {
          const std::size_t cap = nt == 1 || !previous
                                      ? 0
                                      : with_room(out.offset[first(k + 1)] - out.offset[first(k)]) + slack;
          part_[std::size_t(k)] = {start, cap, 0, 0};
          start += cap;
        }
        if (nt > 1 && previous) {
          // Storage that grows is allocated anew with room (not doubled by
          // std::vector, nor copied: the old entries are not needed), the
          // old freed first, so that the peak does not hold both.
          if (start > out.index.capacity()) {
            std::vector<Index>().swap(out.index);
            out.index.reserve(with_room(start));
          }
          out.index.resize(start);
        }
      }  // implicit barrier: the parts are set, out.index sized
      const std::size_t b = first(t), e = first(t + 1);
      Part& mine = part_[std::size_t(t)];
      const bool grow = nt == 1 || !previous;  // one thread, or no sizes to go by
      auto& spill = spill_[std::size_t(t)];
      // Where the thread writes: `base`, `used` of `cap` entries; `done`
      // entries went to its part before it filled and the spill took over.
      Index* base = out.index.data() + mine.start;
      std::size_t used = 0, done = 0;
      std::size_t cap = t == 0 && grow ? out.index.size() : mine.capacity;
      bool in_spill = false;
      auto make_room = [&](std::size_t len) {  // rare: the list grows or the part is full
        if (t == 0 && grow) {
          out.index.resize(used + len + slack);
          base = out.index.data();
          cap = out.index.size();
          return;
        }
        if (!in_spill) {
          in_spill = true;
          done = used;
          used = 0;
        }
        if (spill.size() < used + len) spill.resize(used + len + slack);
        base = spill.data();
        cap = spill.size();
      };
      for (std::size_t i = b; i < e; ++i) {
        const Point xi = x.col(static_cast<Eigen::Index>(i));
        const std::size_t before = done + used;
        if (by_cell) {
          const Stencil st = stencil(cell_of_[i]);
          if (used + st.candidates > cap) make_room(st.candidates);
          used = within_by_cell(xi, st, rank_[i], r2, base, used);
        } else {
          for_each_range(xi, cell_of_[i], r2, [&](Index rb, Index re_) {
            if (used + static_cast<std::size_t>(re_ - rb) > cap) make_room(static_cast<std::size_t>(re_ - rb));
            // Branch-free filter: every candidate is written, the cursor only
            // advances for a real neighbour (half the time of a branch per pair).
            Index* out_ptr = base;
            for (Index k = rb; k < re_; ++k) {
              const Index j = sorted_[k];
              out_ptr[used] = j;
              used += static_cast<std::size_t>(((x.col(j) - xi).squaredNorm() < r2) & (j != i));
            }
          });
        }
        out.offset[i + 1] = static_cast<Index>(done + used - before);  // count for now
      }
      mine.used = in_spill ? done : used;
      mine.spilled = in_spill ? used : 0;
#pragma omp barrier
#pragma omp single
      {
        std::size_t total = 0;
        out.offset[0] = 0;
        for (std::size_t i = 0; i < n; ++i) {
          total += out.offset[i + 1];
          if (total > std::numeric_limits<Index>::max()) overflow = true;
          out.offset[i + 1] = static_cast<Index>(total);
        }
        if (!overflow) {
          for (int k = 0; k < nt; ++k) spilled = spilled || part_[std::size_t(k)].spilled > 0;
          if (spilled) {  // merge: part, then its spill, thread by thread
            // Room for the next list's parts (the margins), and 1/16 more,
            // so that the next lists need no allocation.
            std::vector<Index> merged;
            merged.reserve(with_room(with_room(total) + slack * static_cast<std::size_t>(nt)));
            merged.resize(total);
            for (int k = 0; k < nt; ++k) {
              const Part& p = part_[std::size_t(k)];
              auto to = merged.begin() + static_cast<std::ptrdiff_t>(out.offset[first(k)]);
              to = std::copy_n(out.index.begin() + static_cast<std::ptrdiff_t>(p.start), p.used, to);
              std::copy_n(spill_[std::size_t(k)].begin(), p.spilled, to);
            }
            out.index.swap(merged);
          } else {
            for (int k = 1; k < nt; ++k) {
              const Part& p = part_[std::size_t(k)];
              const auto from = out.index.begin() + static_cast<std::ptrdiff_t>(p.start);
              const auto to = out.index.begin() + static_cast<std::ptrdiff_t>(out.offset[first(k)]);
              if (to != from) std::copy(from, from + static_cast<std::ptrdiff_t>(p.used), to);  // to < from
            }
            out.index.resize(total);
          }
        }
      }
    }
    if (spilled)  // a spill is rare (the first list, or a jump in the counts): hold no buffers between lists
      for (auto& buffer : spill_) std::vector<Index>().swap(buffer);
    if (overflow) throw InvalidArgument("CellList::neighbor_list: more than 2^32 pairs; reduce N or the radius");
  }

  /// Cell of a point inside the box (row-major, x fastest).
  [[nodiscard]] Index cell_index(const Point& p) const noexcept {
    Index c = 0;
    for (int d = D - 1; d >= 0; --d) {
      auto k = static_cast<Index>((p[d] - lo_[d]) * inv_h_);
      if (k >= dims_[d]) k = dims_[d] - 1;  // p[d] == hi[d] exactly, or round-off at the last face
      c = c * dims_[d] + k;
    }
    return c;
  }

 private:
  template <int M, class F>
  void rows(const Point& xi, Index c, S r2, F& f) const {
    // gap2[d][M + o]: squared gap along axis d from xi to the cell at offset o
    // (infinite outside the grid), shrunk by the round-off margin. With u the
    // offset of xi in its own cell, the gap is u + (|o| - 1) h below it and
    // o h - u above: no branch but the grid's ends.
    std::array<std::array<S, 2 * M + 1>, D> gap2;
    const auto cc = coordinates(c);
    for (int d = 0; d < D; ++d) {
      const S u = xi[d] - lo_[d] - S(cc[d]) * h_;
      gap2[d][M] = 0;
      for (int o = 1; o <= M; ++o) {
        const S below = std::max(S(0), u + S(o - 1) * h_ - margin_), above = std::max(S(0), S(o) * h_ - u - margin_);
        gap2[d][M - o] = cc[d] >= Index(o) ? below * below : std::numeric_limits<S>::infinity();
        gap2[d][M + o] = cc[d] + Index(o) < dims_[d] ? above * above : std::numeric_limits<S>::infinity();
      }
    }
    // A row's end cells are dropped while their gap, with the row's, reaches
    // r: counted, not searched (gaps grow away from the own cell).
    auto row = [&](Index base, S g2) {
      if (!(g2 < r2)) return;
      int x_lo = 0, x_hi = 2 * M;
      for (int o = 0; o < M; ++o) {
        x_lo += !(gap2[0][o] + g2 < r2);
        x_hi -= !(gap2[0][2 * M - o] + g2 < r2);
      }
      f(cell_start_[base + cc[0] + x_lo - M], cell_start_[base + cc[0] + x_hi - M + 1]);
    };
    if constexpr (D == 2) {
      for (int y = 0; y <= 2 * M; ++y) row((cc[1] + y - M) * dims_[0], gap2[1][y]);
    } else {
      for (int z = 0; z <= 2 * M; ++z) {
        if (!(gap2[2][z] < r2)) continue;
        for (int y = 0; y <= 2 * M; ++y)
          row(((cc[2] + z - M) * dims_[1] + cc[1] + y - M) * dims_[0], gap2[1][y] + gap2[2][z]);
      }
    }
  }

  // One cell per radius: the 3^D cells around c, whole (one range per row;
  // cutting the corners costs more than the candidates it saves, measured).
  template <class F>
  void whole_stencil(Index c, F&& f) const {
    const auto cc = coordinates(c);
    const Index x_lo = cc[0] > 0 ? cc[0] - 1 : 0, x_hi = std::min<Index>(cc[0] + 1, dims_[0] - 1);
    const Index y_lo = cc[1] > 0 ? cc[1] - 1 : 0, y_hi = std::min<Index>(cc[1] + 1, dims_[1] - 1);
    auto row = [&](Index base) { f(cell_start_[base + x_lo], cell_start_[base + x_hi + 1]); };
    if constexpr (D == 2) {
      for (Index y = y_lo; y <= y_hi; ++y) row(y * dims_[0]);
    } else {
      const Index z_lo = cc[2] > 0 ? cc[2] - 1 : 0, z_hi = std::min<Index>(cc[2] + 1, dims_[2] - 1);
      for (Index z = z_lo; z <= z_hi; ++z)
        for (Index y = y_lo; y <= y_hi; ++y) row((z * dims_[1] + y) * dims_[0]);
    }
  }

  // The rows of whole_stencil(c), as ranges of cell_order(), and how many
  // candidates they hold: walked once, for the room check and the search.
  struct Stencil {
    std::array<std::array<Index, 2>, D == 2 ? 3 : 9> rows;
    int count = 0;
    std::size_t candidates = 0;
  };
  [[nodiscard]] Stencil stencil(Index c) const {
    Stencil st;
    whole_stencil(c, [&](Index rb, Index re_) {
      st.rows[std::size_t(st.count++)] = {rb, re_};
      st.candidates += re_ - rb;
    });
    return st;
  }

  // The cell's coordinates along each axis (row-major, x fastest).
  [[nodiscard]] std::array<Index, D> coordinates(Index c) const noexcept {
    std::array<Index, D> cc;
    for (int d = 0; d < D; ++d) {
      cc[d] = c % dims_[d];
      c /= dims_[d];
    }
    return cc;
  }

  // The neighbours of the particle at xi, at `self` in cell_order(), among
  // the candidates of its cell's stencil `st`, written to out from position
  // `used` on (room for all of them); returns the new position. Row by row, in
  // chunks: the squared distances from the coordinates in cell order, in a
  // loop the compiler vectorises (x, y, z summed in that order, as
  // squaredNorm does), then a branch-free filter: every candidate is
  // written, the cursor only advances for a real neighbour (half the time
  // of a branch per pair). Out of line: inlined, it made the m >= 2 search
  // of neighbor_list 1.02-1.04 times slower (GCC 12).
  [[gnu::noinline]] std::size_t within_by_cell(const Point& xi, const Stencil& st, Index self, S r2, Index* out,
                                               std::size_t used) const noexcept {
    const auto n = sorted_.size();
    std::array<S, chunk> d2;
    for (int row = 0; row < st.count; ++row) {
      const auto [rb, re_] = st.rows[std::size_t(row)];
      for (Index from = rb; from < re_; from += Index(chunk)) {
        const std::size_t m = std::min<std::size_t>(chunk, re_ - from);
        std::array<const S*, D> at;
        for (int d = 0; d < D; ++d) at[std::size_t(d)] = by_cell_.data() + std::size_t(d) * n + from;
        for (std::size_t k = 0; k < m; ++k) {
          S s = 0;
          for (int d = 0; d < D; ++d) {
            const S dx = at[std::size_t(d)][k] - xi[d];
            s += dx * dx;
          }
          d2[k] = s;
        }
        if (self >= from && self - from < m) d2[self - from] = r2;  // not its own neighbour
        used = keep_within(sorted_.data() + from, d2.data(), m, r2, out, used);
      }
    }
    return used;
  }

  // The filter of within_by_cell, out of line: inlined, GCC 12 kept the
  // cursor in memory, a store and a load per candidate (the 3D list at
  // 2.1 l0 in 0.95 of the old time instead of 0.84).
  [[gnu::noinline]] static std::size_t keep_within(const Index* j, const S* d2, std::size_t m, S r2, Index* out,
                                                   std::size_t used) noexcept {
    for (std::size_t k = 0; k < m; ++k) {
      out[used] = j[k];
      used += static_cast<std::size_t>(d2[k] < r2);
    }
    return used;
  }

  // Capacity for a list of `entries`, with 1/16 to grow into.
  static constexpr std::size_t with_room(std::size_t entries) noexcept { return entries + entries / 16; }
  static constexpr std::size_t slack = 4096;  // entries a part, or storage that grows, gets beyond that

  static constexpr int max_subdivisions = 4;
  static constexpr int chunk = 64;  // candidates whose distances are computed at once
  Point lo_, hi_;
  int m_;
  S search_, h_, inv_h_, margin_;
  std::array<Index, D> dims_{};
  std::vector<Index> cell_start_, cursor_, cell_of_, sorted_;
  std::vector<Index> rank_;  // rank_[i]: where particle i stands in sorted_
  std::vector<S> by_cell_;   // D arrays of n: the coordinates in cell order
  // A thread's part of the list being written: where it starts in the
  // list's storage, how many entries it may take there, how many it took,
  // and how many went to the thread's spill buffer after it filled.
  struct Part {
    std::size_t start = 0, capacity = 0, used = 0, spilled = 0;
  };
  std::vector<std::vector<Index>> spill_;
  std::vector<Part> part_;
};

static_assert(NeighborSearch<CellList<2>, 2, double>);

}  // namespace mps::neighbors
