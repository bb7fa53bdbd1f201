#pragma once
// No turbulence model: the viscosity is the molecular one only.

#include <string_view>

#include "mps/operators/common.hpp"

namespace mps::turbulence {

struct None {
  static constexpr std::string_view name = "none";
  static constexpr bool enabled = false;

  /// Takes (and ignores) a model constant, like every turbulence model.
  explicit constexpr None(double = 0) noexcept {}

  template <int D, std::floating_point S, Kernel K, operators::ParticleFilter F>
  void eddy_viscosity(const VecField<D, S>&, const neighbors::NeighborList&, const K&, const VecField<D, S>&, S, S,
                      ScalarField<S>& nu_t, const F&) const {
    nu_t.setZero();
  }
};

}  // namespace mps::turbulence
