#pragma once
// No turbulence model: the viscosity is the molecular one only.

#include <string_view>

#include "mps/core/parameter.hpp"
#include "mps/operators/context.hpp"

namespace mps::turbulence {

struct None {
  static constexpr std::string_view name = "none";
  static constexpr bool enabled = false;
  using parameters = NoParameters;

  explicit constexpr None(const parameters& = {}) noexcept {}

  template <class Ctx, operators::ParticleFilter T, operators::ParticleFilter F>
  void eddy_viscosity(const Ctx& c, const VecField<Ctx::dimension, typename Ctx::scalar>&, typename Ctx::scalar,
                      const T&, const F&, ScalarField<typename Ctx::scalar>& nu_t) const {
    nu_t.setZero(static_cast<Eigen::Index>(c.size()));
  }
};

}  // namespace mps::turbulence
