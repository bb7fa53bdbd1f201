// Must not compile: a kernel without radius() fails with the concept's message
// "Model::kernel must satisfy mps::kernels::Kernel".
#include "mps/mps.hpp"

struct NoRadius {
  using scalar = double;
  static constexpr const char* name = "no radius";
  explicit NoRadius(double) {}
  double operator()(double r) const { return 1.0 - r; }
};

struct Model : mps::model<2> {
  using kernel = NoRadius;
};

int main() {
  mps::Solver<Model>* sim = nullptr;
  return sim ? int(sim->steps()) : 0;
}
