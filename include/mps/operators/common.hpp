#pragma once
// Shared pieces of the MPS particle-interaction operators (Koshizuka & Oka 1996).
// Each operator sums over the CSR neighbour list; `active` selects which
// particles take part (as target i and as neighbour j). Inactive targets get 0.

#include <cmath>
#include <cstddef>

#include "mps/core/concepts.hpp"
#include "mps/neighbors/neighbor_list.hpp"

namespace mps::operators {

/// Every particle takes part.
struct All {
  constexpr bool operator()(std::size_t) const noexcept { return true; }
};

/// A predicate over particle indices.
template <class P>
concept ParticleFilter = requires(const P& p, std::size_t i) {
  { p(i) } -> std::convertible_to<bool>;
};

using neighbors::NeighborList;

}  // namespace mps::operators
