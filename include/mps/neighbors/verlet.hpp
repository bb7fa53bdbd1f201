#pragma once
// A Verlet list with a skin over a fixed-radius search (Verlet 1967): the list
// holds every pair closer than re + skin, so it stays complete for re until
// some particle has moved more than half the skin since it was built. Every
// `reorder_every` builds the particles are first sorted by cell, so that
// neighbours lie close in memory (one permutation applied to every field).
//
// Within each particle's list the neighbours closer than re at the build come
// first, those in the skin after (each group in the search's order). The
// operators skip the neighbours beyond re as they go; with the skin entries
// mixed in, that test was a branch mispredicted about once in five pairs in a
// moving flow (measured: a dam break ran 1.3x faster with a skin of 0.2 l0
// instead of 0.4 l0 before this ordering); sorted, it fails only for the few
// pairs that crossed re since the build.

#include <algorithm>
#include <cmath>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif
#include <concepts>
#include <string_view>

#include "mps/core/error.hpp"
#include "mps/core/parameter.hpp"
#include "mps/neighbors/cell_list.hpp"
#include "mps/neighbors/concept.hpp"

namespace mps::neighbors {

template <class Search, int D, std::floating_point S>
  requires NeighborSearch<Search, D, S>
class Verlet {
 public:
  static constexpr std::string_view name = "Verlet list with skin over a cell list";

  struct parameters {
    S skin_over_l0 = S(0.4);  ///< skin / l0 (0: rebuild at every use)
    int reorder_every = 200;  ///< sort particles by cell every this many builds (0: never)
    template <class V>
    void describe(V& v) {
      v(Spec{.key = "skin_over_l0", .flag = "skin", .label = "neighbour-list skin / l0", .lo = 0, .hi = 2}, skin_over_l0);
      v(Spec{.key = "reorder_every", .flag = "reorder-every", .label = "reorder by cell every this many list builds",
             .note = "0: never", .lo = 0, .hi = 1e9},
        reorder_every);
    }
  };

  Verlet(const parameters& p, const Vec<D, S>& lo, const Vec<D, S>& hi, S re, S l0)
      : prm_(p), l0_(l0), re_(re), radius_(re + p.skin_over_l0 * l0), search_(make_search(lo, hi, radius_, l0)) {
    validate_fields(p, name);
  }

  [[nodiscard]] const NeighborList& list() const noexcept { return list_; }
  [[nodiscard]] S radius() const noexcept { return radius_; }
  /// The search the list is built with (its cells).
  [[nodiscard]] const Search& search() const noexcept { return search_; }
  [[nodiscard]] long builds() const noexcept { return builds_; }
  [[nodiscard]] long reorders() const noexcept { return reorders_; }
  [[nodiscard]] const VecField<D, S>& positions_at_build() const noexcept { return x_at_build_; }

  /// Whether some particle moved more than half the skin since the last build.
  [[nodiscard]] bool stale(const VecField<D, S>& x) const {
    if (static_cast<std::size_t>(x.cols()) != list_.size() || prm_.skin_over_l0 <= 0) return true;
    const auto n = static_cast<std::ptrdiff_t>(x.cols());
    const S limit2 = std::pow(S(0.5) * prm_.skin_over_l0 * l0_, 2);
    S worst = 0;
#pragma omp parallel for reduction(max : worst)
    for (std::ptrdiff_t i = 0; i < n; ++i) worst = std::max(worst, (x.col(i) - x_at_build_.col(i)).squaredNorm());
    return worst > limit2;
  }

  /// Builds the list at x, reordering the particles first when due.
  template <class Permute>
  void rebuild(const VecField<D, S>& x, Permute&& permute) {
    search_.build(x);
    if (prm_.reorder_every > 0 && builds_ % prm_.reorder_every == 0) {
      permute(search_.cell_order());  // x now holds the reordered positions
      search_.build(x);
      ++reorders_;
    }
    search_.neighbor_list(x, radius_, list_);
    inner_first(x);
    x_at_build_ = x;
    ++builds_;
  }

  /// After a checkpoint: the list exactly as it was built at x_at_build.
  void restore(const VecField<D, S>& x_at_build, long builds, long reorders) {
    x_at_build_ = x_at_build;
    builds_ = builds;
    reorders_ = reorders;
    search_.build(x_at_build_);
    search_.neighbor_list(x_at_build_, radius_, list_);
    inner_first(x_at_build_);
  }

 private:
  // A search that can cut its cells finer gets two cells per radius once the
  // radius reaches 3 l0 (half-cells then hold about 1.5^D particles): in the
  // neighbour benchmark (10^6 points, one thread) the 3D list at 3.5 l0, the
  // solver's re + skin, builds in half the time, the 2D one in 0.85 of it;
  // at 2.1 l0 one cell per radius is faster (benchmarks/README.md).
  static Search make_search(const Vec<D, S>& lo, const Vec<D, S>& hi, S radius, S l0) {
    if constexpr (std::constructible_from<Search, Vec<D, S>, Vec<D, S>, S, int>) {
      if (radius >= 3 * l0) {
        try {
          return Search(lo, hi, radius, 2);
        } catch (const InvalidArgument&) {  // 2^D times the cells is too many: one per radius
        }
      }
      return Search(lo, hi, radius, 1);
    } else
      return Search(lo, hi, radius);
  }

  // Stable partition of each particle's list: closer than re first.
  void inner_first(const VecField<D, S>& x) {
    const S re2 = re_ * re_;
    const auto n = static_cast<std::ptrdiff_t>(list_.size());
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    if (static_cast<int>(scratch_.size()) < threads) scratch_.resize(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
    {
      int t = 0;
#ifdef _OPENMP
      t = omp_get_thread_num();
#endif
      auto& skin = scratch_[static_cast<std::size_t>(t)];
#pragma omp for schedule(static)
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        Index* idx = list_.index.data() + list_.offset[static_cast<std::size_t>(i)];
        const std::size_t m = list_.offset[static_cast<std::size_t>(i) + 1] - list_.offset[static_cast<std::size_t>(i)];
        if (skin.size() < m) skin.resize(2 * m);
        const Vec<D, S> xi = x.col(i);
        std::size_t a = 0, b = 0;
        for (std::size_t q = 0; q < m; ++q) {  // branch-free: both writes, one cursor advances
          const Index j = idx[q];
          const bool inside = (x.col(j) - xi).squaredNorm() < re2;
          idx[a] = j;
          skin[b] = j;
          a += inside;
          b += !inside;
        }
        std::copy(skin.begin(), skin.begin() + static_cast<std::ptrdiff_t>(b), idx + a);
      }
    }
  }

  parameters prm_;
  S l0_, re_, radius_;
  Search search_;
  NeighborList list_;
  VecField<D, S> x_at_build_;
  std::vector<std::vector<Index>> scratch_;  // per thread: the skin entries of one particle
  long builds_ = 0, reorders_ = 0;
};

/// The default: a Verlet list over the cell list.
template <int D, std::floating_point S = double>
using VerletCellList = Verlet<CellList<D, S>, D, S>;

}  // namespace mps::neighbors
