#pragma once
// Surge-front position of a dam break: the largest x of a fluid particle still
// attached to the bulk, plus half a spacing (a particle stands for the cell of
// edge l0 around it, so the front of the initial column at x = a reads a).
//
// "Attached": the fluid x-coordinates, sorted, are followed from the most
// upstream particle while consecutive gaps stay <= max_gap (default 2 l0, i.e.
// at least one empty lattice column); anything beyond the first larger gap is
// a detached droplet and ignored. Martin & Moyce (1952) likewise tracked the
// leading edge of the continuous sheet.

#include <optional>
#include <vector>

#include "mps/core/particles.hpp"
#include "mps/probes/chain.hpp"

namespace mps::probes {

template <int D, std::floating_point S>
[[nodiscard]] S surge_front(const Particles<D, S>& p, S l0, S max_gap_over_l0 = S(2)) {
  std::vector<S> xs;
  xs.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid) xs.push_back(p.x(0, static_cast<Eigen::Index>(i)));
  const auto top = connected_max(xs, max_gap_over_l0 * l0);
  return top ? *top + S(0.5) * l0 : S(0);
}

}  // namespace mps::probes
