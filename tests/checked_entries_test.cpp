// The checked entries a host calls with input from outside (thmc/host.hpp and beside each
// function): each refuses a bad value naming the parameter, and returns what the unchecked
// function returns for a good one.
#include <thmc/thmc.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace {

template <class F>
std::string refused(F&& f) {
  try {
    f();
  } catch (const thmc::invalid_argument& e) {
    return e.parameter();
  }
  return "(accepted)";
}

using Full = thmc::ContactModel<double, thmc::feature::full>;
using All = thmc::ContactModel<double, thmc::feature::all>;
const thmc::BondProperties<double> kBond{2e5, 1e-4, 1e-3, 1e-2, 9e-5};

TEST(CheckedEntries, CreateBond) {
  const Full::State s{};
  const Full::State a = thmc::checked_create_bond<Full>(s, kBond, 0.0);
  const Full::State b = Full::create_bond(s, kBond, 0.0);
  EXPECT_EQ(a.bond.normal_stiffness, b.bond.normal_stiffness);
  EXPECT_TRUE(Full::bonded(a));
  thmc::BondProperties<double> bad = kBond;
  bad.tensile_resistance = -1;
  EXPECT_EQ(refused([&] { thmc::checked_create_bond<Full>(s, bad, 0.0); }), "properties.tensile_resistance");
  bad = kBond;
  bad.bond_radius = NAN;
  EXPECT_EQ(refused([&] { thmc::checked_create_bond<Full>(s, bad, 0.0); }), "properties.bond_radius");
  // With environment updates E_b divides the next update: 0 is refused there only.
  EXPECT_EQ(refused([&] { thmc::checked_create_bond<All>(All::State{}, kBond, 0.0); }), "youngs_modulus");
  EXPECT_EQ(refused([&] { thmc::checked_create_bond<Full>(s, kBond, -1.0); }), "youngs_modulus");
  Full::State corrupt{};
  corrupt.bond_status = static_cast<thmc::BondStatus>(7);
  EXPECT_NE(refused([&] { thmc::checked_create_bond<Full>(corrupt, kBond, 0.0); }), "(accepted)");
}

TEST(CheckedEntries, UpdateEnvironment) {
  const All::State s = All::create_bond(All::State{}, kBond, 3e9);
  thmc::HydrateProperties<double> h{};
  h.youngs_modulus = 1.5e9;
  h.compressive_strength = 4e6;
  h.tensile_strength = 4e5;
  const All::State a = thmc::checked_update_environment<All>(s, h);
  const All::State b = All::update_environment(s, h);
  EXPECT_EQ(a.bond.normal_stiffness, b.bond.normal_stiffness);
  EXPECT_EQ(a.bond.tensile_resistance, b.bond.tensile_resistance);
  h.youngs_modulus = 0;
  EXPECT_EQ(refused([&] { thmc::checked_update_environment<All>(s, h); }), "hydrate.youngs_modulus");
  h.youngs_modulus = 1e9;
  h.tensile_strength = -1;
  EXPECT_EQ(refused([&] { thmc::checked_update_environment<All>(s, h); }), "hydrate.tensile_strength");
}

TEST(CheckedEntries, Stiffness) {
  const Full::Parameters p{};
  const Full::State s = Full::create_bond(Full::State{}, kBond, 0.0);
  const auto a = thmc::checked_stiffness<Full>(p, s, 1e-4, 1e-4, -1e-7);
  const auto b = Full::stiffness(p, s, 1e-4, 1e-4, -1e-7);
  EXPECT_EQ(a.normal, b.normal);
  EXPECT_EQ(a.twisting, b.twisting);
  EXPECT_EQ(refused([&] { thmc::checked_stiffness<Full>(p, s, 0.0, 1e-4, 0.0); }), "radius_i");
  EXPECT_EQ(refused([&] { thmc::checked_stiffness<Full>(p, s, 1e-4, 1e-4, INFINITY); }), "gap");
  const auto k = thmc::checked_particle_stiffness(p.particle, 1e-4, 2e-4);
  EXPECT_EQ(k.normal, thmc::particle_stiffness(p.particle, 1e-4, 2e-4).normal);
  EXPECT_EQ(refused([&] { thmc::checked_particle_stiffness(p.particle, 1e-4, -1.0); }), "radius_j");
  const double huge = std::numeric_limits<double>::max();
  EXPECT_EQ(refused([&] { thmc::checked_particle_stiffness(p.particle, huge, huge); }).rfind("result of", 0), 0u);
}

TEST(CheckedEntries, TimeStepAndSizeEffectAndZoneBoundary) {
  const thmc::ContactStiffness<double> k{1e5, 2e4, 1e-4, 1e-4};
  const thmc::BodyInertia<double> body{1e-8, 4e-17, 1e-4};
  EXPECT_EQ(thmc::checked_pair_critical_time_step(k, body, body), thmc::pair_critical_time_step(k, body, body));
  EXPECT_EQ(refused([&] { thmc::checked_pair_critical_time_step(k, thmc::BodyInertia<double>{0, 1, 0}, body); }),
            "mass_i");
  EXPECT_EQ(refused([&] { thmc::checked_pair_critical_time_step(thmc::ContactStiffness<double>{-1, 0, 0, 0}, body, body); }),
            "stiffness.normal");
  EXPECT_EQ(refused([] { thmc::validate_time_step(-1e-9); }), "dt");
  thmc::SizeEffect<double> e{};
  e.kind = thmc::SizeEffectKind::constant;
  e.alpha = 0;
  EXPECT_EQ(refused([&] { thmc::validate(e); }), "size_effect.alpha");
  EXPECT_EQ(thmc::zone_boundary_pressure(278.0, 3.0), thmc::unchecked::zone_boundary_pressure(278.0, 3.0));
  EXPECT_EQ(refused([] { thmc::zone_boundary_pressure(-3.0, 0.0); }), "temperature T");
  EXPECT_EQ(refused([] { thmc::zone_boundary_pressure(1e-300, 0.0); }), "temperature T");  // (degrees C?)
}

}  // namespace

// A damped law's checked step takes the masses, refuses a non-positive one, and returns what the
// unchecked step returns.
TEST(CheckedEntries, StepWithMasses) {
  using Damped = thmc::compositions::Damped::law<double>;
  Damped::Parameters p{};
  p.damping.normal_coefficient = 0.5;
  thmc::PairKinematics<double> k{};
  k.position_j = {1.9e-4, 0, 0};
  k.velocity_i = {0.1, 0, 0};
  k.radius_i = k.radius_j = 1e-4;
  const thmc::PairMass<double> m{1e-8, 2e-8};
  const auto a = thmc::checked_step<Damped>(p, Damped::State{}, k, m, 1e-9, 3);
  const auto b = Damped::step(p, Damped::State{}, k, m, 1e-9, 3);
  EXPECT_EQ(a.forces.force_i.x, b.forces.force_i.x);
  EXPECT_NE(a.forces.force_i.x, Damped::step(p, Damped::State{}, k, thmc::PairMass<double>{1e-8, 1e-7}, 1e-9, 3).forces.force_i.x);
  EXPECT_EQ(refused([&] { thmc::checked_step<Damped>(p, Damped::State{}, k, thmc::PairMass<double>{0.0, 1e-8}, 1e-9, 3); }),
            "mass.mass_i");
  EXPECT_EQ(refused([&] { thmc::checked_step<Damped>(p, Damped::State{}, k, thmc::PairMass<double>{1e-8, -1.0}, 1e-9, 3); }),
            "mass.mass_j");
  // A plane partner: mass_j = +inf.
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(thmc::checked_step<Damped>(p, Damped::State{}, k, thmc::PairMass<double>{1e-8, inf}, 1e-9, 3));
}
