// A minimal host, as in the README: parameters, hydrate properties, bond creation, one step.
#include <thmc/bond.hpp>

#include <cstdio>

int main() {
  using Model = thmc::ContactModel<double, thmc::feature::full>;
  thmc::ContactParameters<double> params{};
  thmc::validate(params);
  const thmc::BondParameters<double> bond{};
  const thmc::Environment<double> env{278.0, 10e6, 3.0};
  const auto hydrate = thmc::hydrate_properties(env);

  const double r1 = 1e-4, r2 = 1.2e-4, gap = 1e-6;
  Model::State state{};
  if (thmc::forms_bond(r1, r2, gap, bond.radius_multiplier, bond.critical_slenderness))
    state = Model::create_bond(state, thmc::bond_properties(r1, r2, gap, bond, hydrate), hydrate.youngs_modulus);

  // Two steps of a host: the bond forms at rest, then j moves away by v dt (x_n with v_(n-1/2)).
  const double dt = 1e-8;
  const thmc::Vec3<double> x_i{0, 0, 0}, x_j{r1 + r2 + gap, 0, 0}, v_i{0, 0, 0}, v_j{1e-3, 0, 0}, w{0, 0, 0};
  state = Model::step(params, state, thmc::PairKinematics<double>{x_i, x_j, v_i, v_j, w, w, r1, r2}, dt, 0).state;
  const thmc::PairKinematics<double> k{x_i, x_j + v_j * dt, v_i, v_j, w, w, r1, r2};
  const auto out = Model::step(params, state, k, dt, 1);
  std::printf("thmc %d.%d.%d: bonded %d, force on i %.6g N\n", THMC_VERSION_MAJOR, THMC_VERSION_MINOR,
              THMC_VERSION_PATCH, Model::bonded(out.state), out.forces.force_i.x);
  return Model::bonded(out.state) && out.forces.force_i.x > 0 ? 0 : 1;  // tension pulls i towards j
}
