// Must not compile: a boundary without update_pressure() fails with the
// concept's message "Model::boundary must satisfy mps::boundary::BoundaryHandler".
#include "mps/mps.hpp"

struct NoPressure {
  static constexpr const char* name = "no pressure";
  static constexpr std::array<mps::Kind, 1> kinds{mps::Kind::Wall};
  using parameters = mps::NoParameters;
  explicit NoPressure(const parameters&) {}
  template <class S>
  static mps::boundary::Layers layers(S, S) {
    return {};
  }
  static constexpr bool takes_part(mps::boundary::Use, mps::Kind) { return true; }
  static constexpr double collision_share(mps::Kind) { return 1; }
  template <class St>
  void prescribe_motion(St&) const {}
  template <class St>
  void advance(St&, typename St::S) const {}
};

struct Model : mps::model<2> {
  using boundary = NoPressure;
};

int main() {
  mps::Solver<Model>* sim = nullptr;
  return sim ? int(sim->steps()) : 0;
}
