#pragma once
// Lattice builders: fluid blocks and tanks of wall + dummy layers, all on one
// square (2D) or cubic (3D) lattice of spacing l0. A particle stands for the
// cell of edge l0 around it, so a block [lo, hi] holds centres at
// lo + (k + 1/2) l0 and its particles tile the block exactly.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "mps/core/error.hpp"
#include "mps/core/vec.hpp"

namespace mps::geometry {

namespace detail {
/// Number of lattice cells of edge l0 that fit in a length; a length that is
/// not a whole number of cells (within 1e-6 l0, or the rounding of the scalar
/// type if that is coarser: float) is refused rather than rounded.
template <std::floating_point S>
long cells_in(S length, S l0, const char* what) {
  const S c = length / l0;
  const S r = std::round(c);
  const S tolerance = std::max(S(1e-6), S(8) * std::numeric_limits<S>::epsilon() * std::max(S(1), r));
  if (!(length > 0) || std::abs(c - r) > tolerance) {
    std::ostringstream m;
    m << "geometry: " << what << " = " << length << " m is not a positive whole number of particle spacings (l0 = "
      << l0 << " m, ratio " << c << ")";
    throw InvalidArgument(m.str());
  }
  return static_cast<long>(r);
}
}  // namespace detail

/// Centres of the lattice cells that tile the box [lo, hi].
template <int D, std::floating_point S>
  requires Dimension<D>
std::vector<Vec<D, S>> fill_box(const Vec<D, S>& lo, const Vec<D, S>& hi, S l0) {
  if (!(l0 > 0)) throw InvalidArgument("geometry: spacing l0 must be > 0 m");
  long cells[3] = {1, 1, 1};
  for (int d = 0; d < D; ++d) cells[d] = detail::cells_in(hi[d] - lo[d], l0, "box edge");
  std::vector<Vec<D, S>> out;
  out.reserve(static_cast<std::size_t>(cells[0] * cells[1] * cells[2]));
  for (long k2 = 0; k2 < (D == 3 ? cells[2] : 1); ++k2)
    for (long k1 = 0; k1 < cells[1]; ++k1)
      for (long k0 = 0; k0 < cells[0]; ++k0) {
        const long k[3] = {k0, k1, k2};
        Vec<D, S> p;
        for (int d = 0; d < D; ++d) p[d] = lo[d] + (S(k[d]) + S(0.5)) * l0;
        out.push_back(p);
      }
  return out;
}

template <int D, std::floating_point S>
struct Shell {
  std::vector<Vec<D, S>> wall;   ///< first solid layer(s), touching the fluid region
  std::vector<Vec<D, S>> dummy;  ///< outer layers that complete the kernel support
};

/// Solid layers around the box [lo, hi] (the fluid region). The last axis is
/// vertical; with open_top the shell has no lid and its side walls end at
/// hi[D-1]. Layer k (k = 1 touches the fluid region) is wall for k <=
/// wall_layers and dummy up to wall_layers + dummy_layers. Corners are filled,
/// so every wall particle has full support.
template <int D, std::floating_point S>
  requires Dimension<D>
Shell<D, S> tank(const Vec<D, S>& lo, const Vec<D, S>& hi, S l0, int wall_layers, int dummy_layers,
                 bool open_top = true) {
  if (wall_layers < 1) throw InvalidArgument("geometry: a tank needs at least 1 wall layer");
  if (dummy_layers < 0) throw InvalidArgument("geometry: dummy layer count must be >= 0");
  const int L = wall_layers + dummy_layers;
  long cells[3] = {1, 1, 1};
  for (int d = 0; d < D; ++d) cells[d] = detail::cells_in(hi[d] - lo[d], l0, "tank inner edge");
  Shell<D, S> out;
  long from[3] = {0, 0, 0}, to[3] = {1, 1, 1};  // lattice index range, half-open
  for (int d = 0; d < D; ++d) {
    from[d] = -L;
    to[d] = cells[d] + ((open_top && d == D - 1) ? 0 : L);
  }
  for (long k2 = from[2]; k2 < to[2]; ++k2)
    for (long k1 = from[1]; k1 < to[1]; ++k1)
      for (long k0 = from[0]; k0 < to[0]; ++k0) {
        const long k[3] = {k0, k1, k2};
        long layer = 0;
        Vec<D, S> p;
        for (int d = 0; d < D; ++d) {
          const long outside = k[d] < 0 ? -k[d] : (k[d] >= cells[d] ? k[d] - cells[d] + 1 : 0);
          layer = std::max(layer, outside);
          p[d] = lo[d] + (S(k[d]) + S(0.5)) * l0;
        }
        if (layer == 0) continue;
        (layer <= wall_layers ? out.wall : out.dummy).push_back(p);
      }
  return out;
}

}  // namespace mps::geometry
