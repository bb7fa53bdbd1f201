#pragma once
// The contracts of the neighbour search: a fixed-radius search structure, and
// the component the solver keeps its neighbour list with.

#include <concepts>
#include <string_view>
#include <vector>

#include "mps/core/parameter.hpp"
#include "mps/core/vec.hpp"
#include "mps/neighbors/neighbor_list.hpp"

namespace mps::neighbors {

/// A fixed-radius neighbour search over a box [lo, hi] for radii up to a
/// given search size: build(x), then the CSR list of the pairs closer than a
/// radius <= that size, and an order of the particles that improves locality.
template <class N, int D, class S>
concept NeighborSearch = std::constructible_from<N, Vec<D, S>, Vec<D, S>, S> &&
    requires(N& n, const VecField<D, S>& x, S r, NeighborList& out) {
      { N::name } -> std::convertible_to<std::string_view>;
      n.build(x);
      n.neighbor_list(x, r, out);
      { n.cell_order() } -> std::convertible_to<const std::vector<Index>&>;
    };

/// What the solver keeps its neighbour list with (the model's `neighbors`
/// slot): a list that may hold more than re (a skin), rebuilt when stale.
///  - `name`, `parameters` (described),
///  - constructed from (parameters, domain lo, domain hi, re, l0),
///  - `list()`, the current list; `radius()`, the radius it holds,
///  - `stale(x)`: whether a pair closer than re may be missing at positions x,
///  - `rebuild(x, permute)`: builds the list; it may first reorder the
///    particles, calling permute(order) (new i = old order[i]) to apply one
///    permutation to every per-particle field,
///  - `builds()`, `reorders()`, `positions_at_build()` and
///    `restore(x_at_build, builds, reorders)` for checkpoints.
template <class N, int D, class S>
concept NeighborProvider = requires(N& n, const N& cn, const VecField<D, S>& x, long k,
                                    void (*permute)(const std::vector<Index>&)) {
  { N::name } -> std::convertible_to<std::string_view>;
  requires Described<typename N::parameters>;
  requires std::constructible_from<N, const typename N::parameters&, Vec<D, S>, Vec<D, S>, S, S>;
  { cn.list() } -> std::convertible_to<const NeighborList&>;
  { cn.radius() } -> std::convertible_to<S>;
  { cn.stale(x) } -> std::convertible_to<bool>;
  n.rebuild(x, permute);
  { cn.builds() } -> std::convertible_to<long>;
  { cn.reorders() } -> std::convertible_to<long>;
  { cn.positions_at_build() } -> std::convertible_to<const VecField<D, S>&>;
  n.restore(x, k, k);
};

}  // namespace mps::neighbors
