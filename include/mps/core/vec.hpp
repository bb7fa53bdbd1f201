#pragma once
// Small vocabulary types shared by every component: fixed-size vectors, the
// structure-of-arrays column matrices that hold per-particle vectors, and
// per-particle scalar arrays. Dimension D and scalar S are template parameters.

#include <Eigen/Core>

#include <concepts>
#include <cstdint>

namespace mps {

/// Spatial dimension supported by the library.
template <int D>
concept Dimension = (D == 2 || D == 3);

/// One point or vector in D dimensions.
template <int D, std::floating_point S = double>
using Vec = Eigen::Matrix<S, D, 1>;

/// Per-particle vectors as columns (column i = particle i): structure of arrays.
template <int D, std::floating_point S = double>
using VecField = Eigen::Matrix<S, D, Eigen::Dynamic>;

/// Per-particle scalars.
template <std::floating_point S = double>
using ScalarField = Eigen::Array<S, Eigen::Dynamic, 1>;

/// Particle index type. 32 bits halve the neighbour list's memory traffic; the
/// containers that use it refuse sizes beyond its range instead of wrapping.
using Index = std::uint32_t;

}  // namespace mps
