// Must not compile: a pressure scheme without signal_speed() fails with the
// concept's message "Model::pressure must satisfy mps::pressure::PressureScheme".
#include "mps/mps.hpp"

struct NoSignalSpeed {
  static constexpr const char* name = "no signal speed";
  using parameters = mps::NoParameters;
  explicit NoSignalSpeed(const parameters&) {}
  static constexpr bool solves(mps::Kind k) { return k == mps::Kind::Fluid; }
  template <class St>
  void initialize(St&) {}
  template <class St>
  void update(St&, typename St::S) {}
};

struct Model : mps::model<2> {
  using pressure = NoSignalSpeed;
};

int main() {
  mps::Solver<Model>* sim = nullptr;
  return sim ? int(sim->steps()) : 0;
}
