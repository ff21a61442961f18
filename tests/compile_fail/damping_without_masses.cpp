// Must NOT compile: a law with the damping part stepped without the pair's masses.
#include <thmc/bond.hpp>

int main() {
  using Model = thmc::ContactModel<double, thmc::feature::full | thmc::feature::damping>;
  const Model::Parameters p{};
  const thmc::PairKinematics<double> k{{0, 0, 0}, {2e-4, 0, 0}, {}, {}, {}, {}, 1e-4, 1e-4};
  const auto r = Model::step(p, Model::State{}, k, 1e-8, 0);
  (void)r;
  return 0;
}
