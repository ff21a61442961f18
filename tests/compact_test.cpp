// thmc/compact.hpp: a state packed (reals as floats but the lengths) and unpacked. Checked field by
// field against the rule itself (a length back to the bit, another real equal to its float
// rounding, integers and codes exact), on states met along random bonded and particle motions, for
// every composition; and a bonded pair at rest whose history is stored compactly every step keeps
// its bond force (the gap kept in double: a float gap would drift it).
#include <thmc/compact.hpp>
#include <thmc/thmc.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "support/pair_motion.hpp"

namespace {

template <class Model>
std::vector<typename Model::State> sample_states(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<typename Model::State> out;
  const typename Model::Parameters params{};
  for (int pair = 0; pair < 9; ++pair) {
    thmc::PairKinematics<double> k{};
    k.radius_i = 1e-4;
    k.radius_j = 1e-4 * (1 + 0.5 * u(rng));
    k.position_j = {k.radius_i + k.radius_j - 1e-6 + 2e-6 * u(rng), 1e-6 * u(rng), 0.0};
    typename Model::State s{};
    if constexpr (Model::has_bond) {
      const thmc::BondProperties<double> p = thmc_test::test_bond();
      if (pair % 3 != 0) {
        if constexpr (Model::has_environment_updates) s = Model::create_bond(s, p, 1e8);
        else s = Model::create_bond(s, p);
      }
    }
    for (int n = 0; n < 40; ++n) {
      const double speed = 0.1 * pair;
      k.velocity_j = {speed * (1 + u(rng)), speed * u(rng), speed * u(rng)};
      k.angular_velocity_j = {300 * u(rng), 300 * u(rng), 300 * u(rng)};
      if constexpr (Model::has_damping) s = Model::step(params, s, k, thmc::PairMass<double>{1e-8, 2e-8}, 1e-8, n).state;
      else s = Model::step(params, s, k, 1e-8, n).state;
      k.position_j = k.position_j + k.velocity_j * 1e-8;
    }
    out.push_back(s);
  }
  return out;
}

// What the rule makes of one real: a length unchanged, another rounded to float.
double expected(const thmc::FieldInfo& f, double v) {
  return std::strcmp(f.unit, "m") == 0 ? v : static_cast<double>(static_cast<float>(v));
}

template <class Model>
void check_round_trip(const char* name) {
  using State = typename Model::State;
  using Compact = thmc::CompactState<State>;
  ASSERT_EQ(Compact::bytes() % 8, 0u) << name;
  ASSERT_LT(Compact::bytes(), sizeof(State)) << name;
  for (const State& s : sample_states<Model>(11)) {
    std::vector<unsigned char> record(Compact::bytes(), 0xAB);
    Compact::pack(s, record.data());
    const State back = Compact::unpack(record.data());
    std::vector<std::string> fields;
    std::vector<double> want, got;
    const auto flatten = [](const State& x, std::vector<double>& values, std::vector<std::string>* names,
                            bool rounded) {
      thmc::for_each_field(x, [&](const thmc::FieldInfo& f, const auto& v) {
        using T = std::decay_t<decltype(v)>;
        const auto one = [&](double c, const char* part) {
          values.push_back(rounded ? expected(f, c) : c);
          if (names) names->push_back(std::string(f.name) + part);
        };
        if constexpr (std::is_floating_point_v<T>) one(double(v), "");
        else if constexpr (std::is_integral_v<T>) one(double(v), "");
        else if constexpr (std::is_enum_v<T>) one(double(static_cast<int>(v)), "");
        else one(double(v.x), ".x"), one(double(v.y), ".y"), one(double(v.z), ".z");
      });
    };
    flatten(s, want, &fields, true);
    flatten(back, got, nullptr, false);
    ASSERT_EQ(want.size(), got.size());
    for (std::size_t k = 0; k < want.size(); ++k) EXPECT_EQ(want[k], got[k]) << name << ": " << fields[k];
    // the bond status where offset() says it is
    if constexpr (Model::has_bond) {
      thmc::BondStatus status;
      std::memcpy(&status, record.data() + Compact::offset("bond_status"), sizeof status);
      EXPECT_EQ(status, s.bond_status) << name;
    }
  }
  EXPECT_EQ(Compact::offset("no_such_field"), -1);
}

}  // namespace

TEST(CompactState, EveryFieldFollowsTheRuleInEveryComposition) {
  thmc::for_each_composition([](auto entry) {
    using Entry = decltype(entry);
    check_round_trip<typename Entry::template law<double>>(Entry::name);
  });
}

TEST(CompactState, FingerprintIsNotTheStatesAndDiffersBetweenLayouts) {
  using Full = thmc::ContactModel<double, thmc::feature::full>::State;
  using All = thmc::ContactModel<double, thmc::feature::all>::State;
  EXPECT_NE(thmc::CompactState<All>::fingerprint(), thmc::state_layout_fingerprint<All>());
  EXPECT_NE(thmc::CompactState<All>::fingerprint(), thmc::CompactState<Full>::fingerprint());
}

// A bonded pair held still at a gap whose float rounding is far from it, its state stored compactly
// after every step: the bond normal force stays what it was (a gap rounded to float would add
// K_nb (round(g) - g) each step, about 1e-6 N here, 1e-2 N over 1e4 steps).
TEST(CompactState, BondAtRestKeepsItsForce) {
  using Model = thmc::ContactModel<double, thmc::feature::full>;
  using Compact = thmc::CompactState<Model::State>;
  const thmc::BondProperties<double> p = thmc_test::test_bond();
  thmc::PairKinematics<double> k{};
  k.radius_i = k.radius_j = 1e-4;
  const double gap = 1.2345678912345e-6;
  ASSERT_GT(std::fabs(double(float(gap)) - gap), 1e-15);
  k.position_j = {k.radius_i + k.radius_j + gap, 0.0, 0.0};
  Model::State s = Model::create_bond(Model::State{}, p);
  std::vector<unsigned char> record(Compact::bytes());
  const Model::Parameters params{};
  s = Model::step(params, s, k, 1e-8, 0).state;  // the first step sets the frame
  const double force = s.bond_normal_force;
  for (int n = 1; n <= 10000; ++n) {
    Compact::pack(s, record.data());
    s = Model::step(params, Compact::unpack(record.data()), k, 1e-8, n).state;
  }
  EXPECT_EQ(s.bond_normal_force, force);
}
