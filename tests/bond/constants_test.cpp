// The descriptors say which fields of a state are the bond's constants (FieldInfo::per_bond: set
// when it forms and by update_environment) and which are history: a step, over any motion and
// through breakage, must leave the constants' bits as they were.
#include <thmc/bond.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "support/pair_motion.hpp"

namespace {

template <class Real>
thmc::BondProperties<Real> test_bond_of() {
  const thmc::BondProperties<double> b = thmc_test::test_bond();
  return {Real(b.normal_stiffness), Real(b.rolling_stiffness), Real(b.tensile_resistance),
          Real(b.compressive_resistance), Real(b.bond_radius)};
}

template <class State>
std::vector<unsigned char> constant_bytes(const State& s) {
  std::vector<unsigned char> bytes;
  thmc::for_each_field(s, [&](const thmc::FieldInfo& f, const auto& v) {
    if (!f.per_bond) return;
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof v);
  });
  return bytes;
}

template <class State>
std::set<std::string> constant_names() {
  std::set<std::string> names;
  const State s{};
  thmc::for_each_field(s, [&](const thmc::FieldInfo& f, const auto&) {
    if (f.per_bond) names.insert(f.name);
  });
  return names;
}

template <class Model>
void steps_keep_the_constants(unsigned seed) {
  using Real = typename Model::real_type;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const typename Model::Parameters params{};
  int broke = 0, steps = 0;
  for (int pair = 0; pair < 40; ++pair) {
    thmc::PairKinematics<Real> k{};
    k.radius_i = Real(1e-4);
    k.radius_j = Real(1e-4 * (1 + 0.5 * u(rng)));
    k.position_j = {Real(k.radius_i + k.radius_j + 2e-6 * u(rng)), Real(1e-6 * u(rng)), Real(0)};
    typename Model::State s{};
    if constexpr (Model::has_environment_updates)
      s = Model::create_bond(s, test_bond_of<Real>(), Real(1e8));
    else
      s = Model::create_bond(s, test_bond_of<Real>());
    const Real speed = Real(0.02 * (pair + 1));  // the later pairs pull hard enough to break
    for (int n = 0; n < 200; ++n, ++steps) {
      // a pull along the line of centres, with a random wobble of every component
      k.velocity_j = {Real(speed * (1 + 0.3 * u(rng))), Real(0.3 * speed * u(rng)), Real(0.3 * speed * u(rng))};
      k.angular_velocity_i = {Real(200 * u(rng)), Real(200 * u(rng)), Real(200 * u(rng))};
      const auto before = constant_bytes(s);
      const bool intact = Model::bonded(s);
      const auto r = Model::step(params, s, k, Real(1e-8), n);
      ASSERT_EQ(constant_bytes(r.state), before) << "pair " << pair << " step " << n;
      broke += intact && !Model::bonded(r.state);
      s = r.state;
      k.position_i = k.position_i + k.velocity_i * Real(1e-8);
      k.position_j = k.position_j + k.velocity_j * Real(1e-8);
    }
  }
  EXPECT_GT(broke, 0) << "no bond broke: breakage untested";
  EXPECT_GT(steps, 0);
}

TEST(BondConstants, TheDescriptorsNameThem) {
  using Full = thmc::ContactModel<double, thmc::feature::full>;
  using All = thmc::ContactModel<double, thmc::feature::all>;
  const std::set<std::string> bond = {"bond.normal_stiffness", "bond.rolling_stiffness", "bond.tensile_resistance",
                                      "bond.compressive_resistance", "bond.bond_radius"};
  EXPECT_EQ(constant_names<Full::State>(), bond);
  std::set<std::string> all = bond;
  all.insert("bond_youngs_modulus");  // with environment updates: the E_b the stiffness scales from
  EXPECT_EQ(constant_names<All::State>(), all);
  using ParticleOnly = thmc::ContactModel<double, thmc::feature::particle_only>;
  EXPECT_TRUE(constant_names<ParticleOnly::State>().empty());
}

TEST(BondConstants, NoStepChangesThemThroughBreakage) {
  steps_keep_the_constants<thmc::ContactModel<double, thmc::feature::full>>(1);
  steps_keep_the_constants<thmc::ContactModel<double, thmc::feature::all>>(2);
  steps_keep_the_constants<thmc::ContactModel<float, thmc::feature::all>>(3);
}

TEST(BondConstants, AnEnvironmentUpdateChangesThem) {
  using All = thmc::ContactModel<double, thmc::feature::all>;
  const All::State s = All::create_bond(All::State{}, thmc_test::test_bond(), 1e8);
  thmc::HydrateProperties<double> h{};
  h.youngs_modulus = 2e8;
  h.compressive_strength = 5e6;
  h.tensile_strength = 1e6;
  EXPECT_NE(constant_bytes(All::update_environment(s, h)), constant_bytes(s));
}

}  // namespace
