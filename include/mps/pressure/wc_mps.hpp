#pragma once
// The weakly compressible MPS pressure (Shakibaeinia & Jin 2010; Jafari
// Nodoushan et al. 2015, eq. 3, 20, 22): at the predicted positions, recount
//   n*_i = sum_j w_ij                       (Koshizuka & Oka 1996, eq. 5)
//   p_i  = B [ (n*_i/n0)^gamma - 1 ]        (the model's equation of state)
//   p_i  = 0 if the free-surface test marks i (n* < beta n0),
// and, unless keep_negative_pressure, p_i = max(p_i, 0): the common WC-MPS
// guard against tensile clustering (the paper does not say).

#include <string_view>

#include "mps/boundary/concept.hpp"
#include "mps/core/parameter.hpp"
#include "mps/operators/number_density.hpp"
#include "mps/pressure/concept.hpp"

namespace mps::pressure {

struct WcMps {
  static constexpr std::string_view name = "WC-MPS: number density recount + equation of state (Shakibaeinia & Jin 2010)";

  struct parameters {
    bool keep_negative_pressure = false;  ///< false: fluid p < 0 is set to 0
    template <class V>
    void describe(V& v) {
      v(Spec{.key = "keep_negative_pressure", .flag = "keep-negative-pressure",
             .label = "keep fluid pressures below zero instead of clamping them to 0"},
        keep_negative_pressure);
    }
  };

  WcMps() : WcMps(parameters{}) {}
  explicit WcMps(const parameters& p) : prm(p) {}

  /// The fluid only: the boundary gives its particles their pressure.
  [[nodiscard]] static constexpr bool solves(Kind k) noexcept { return k == Kind::Fluid; }

  template <class St>
  [[nodiscard]] typename St::S signal_speed(const St& s) const {
    return s.eos.sound_speed();
  }

  /// The pressure of the initial positions (the particles' given pressure is
  /// not state for this scheme).
  template <class St>
  void initialize(St& s) {
    update(s, typename St::S(0));
  }

  template <class St>
  void update(St& s, typename St::S) {
    using S = typename St::S;
    using B = typename St::boundary_type;
    auto& P = s.particles;
    const auto c = s.context();
    const S n0 = s.reference.n0;
    const bool clamp = !prm.keep_negative_pressure;
    const auto counted = boundary::participants<B, boundary::Use::number_density>(P.kind);
    operators::for_each_target(P.size(), boundary::fluid(P.kind), [&](std::size_t i) {
      operators::NumberDensitySum<S> ns;
      c.for_each_pair(i, counted, ns);
      const auto k = static_cast<Eigen::Index>(i);
      P.n[k] = ns.sum;
      S p = s.eos.pressure(ns.sum / n0);
      if (s.free_surface.is_surface(ns.sum, n0))
        p = 0;
      else if (clamp && p < 0)
        p = 0;
      P.p[k] = p;
    });
  }

  parameters prm;
};

}  // namespace mps::pressure
