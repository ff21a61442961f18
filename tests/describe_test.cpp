// The descriptors of thmc/describe.hpp: the field walk of every state composition (byte layout,
// names, i <-> j mirroring) and the parameter tables behind validate().
#include <thmc/compositions.hpp>
#include <thmc/describe.hpp>
#include <thmc/host.hpp>
#include <thmc/hydrate.hpp>
#include <thmc/law.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "support/expect_invalid.hpp"
#include "support/pair_motion.hpp"

namespace {

namespace feature = thmc::feature;

// The compositions under test: the library's named ones (thmc/compositions.hpp), then three that
// only the tests use.
namespace named = thmc::compositions;
using ParticleOnly = named::ParticleOnly::law<double>;
using Full = named::Full::law<double>;
using All = named::All::law<double>;
using AllEnergy = named::AllEnergy::law<double>;
using HertzBond = named::HertzMindlin::law<double>;
using Damped = named::Damped::law<double>;
using Plain = thmc::ContactModel<double, 0>;
using BondOnly = thmc::ContactModel<double, feature::bond>;
using FullFloat = thmc::ContactModel<float, feature::full>;

// ---- independent definitions, read off the struct declarations ----

/// The fields negated when i and j swap: the normal and every vector acting on sphere i.
const std::set<std::string> kNegated = {"normal", "particle_shear_force", "particle_rolling_moment",
                                        "bond_shear_force", "bond_rolling_moment"};

const std::vector<std::string> kBondCore = {"bond.normal_stiffness", "bond.rolling_stiffness",
                                            "bond.tensile_resistance", "bond.compressive_resistance",
                                            "bond.bond_radius", "bond_normal_force", "bond_shear_force",
                                            "breakage_step", "bond_status", "failure_side", "failure_term"};

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// The expected fields in walk order: the normal, the particle part's, the bond part's.
template <class Model>
std::vector<std::string> expected_fields();
template <>
std::vector<std::string> expected_fields<Plain>() {
  return {"normal", "gap", "particle_shear_force"};
}
template <>
std::vector<std::string> expected_fields<ParticleOnly>() {
  return {"normal", "gap", "particle_shear_force", "particle_rolling_moment", "particle_twisting_moment"};
}
template <>
std::vector<std::string> expected_fields<BondOnly>() {
  return concat({"normal", "gap", "particle_shear_force"}, kBondCore);
}
template <>
std::vector<std::string> expected_fields<Full>() {
  return concat(concat(expected_fields<ParticleOnly>(), kBondCore), {"bond_rolling_moment", "bond_twisting_moment"});
}
template <>
std::vector<std::string> expected_fields<All>() {
  return concat(expected_fields<Full>(), {"bond_youngs_modulus"});
}
template <>
std::vector<std::string> expected_fields<AllEnergy>() {
  return expected_fields<All>();  // the energy budget stores nothing
}
template <>
std::vector<std::string> expected_fields<FullFloat>() {
  return expected_fields<Full>();
}
template <>
std::vector<std::string> expected_fields<HertzBond>() {
  return expected_fields<Full>();
}
template <>
std::vector<std::string> expected_fields<Damped>() {
  return expected_fields<Full>();  // dashpots store nothing
}

/// One visited field: where it lives in the state and how it is described.
struct Field {
  std::string name;
  std::size_t offset, size;
  thmc::Mirror mirror;
  int codes;
  bool is_enum;
};

template <class State>
std::vector<Field> walk(State& s) {
  std::vector<Field> out;
  const auto* base = reinterpret_cast<const unsigned char*>(&s);
  thmc::for_each_field(s, [&](const thmc::FieldInfo& f, auto& v) {
    using T = std::remove_cv_t<std::remove_reference_t<decltype(v)>>;
    const auto* at = reinterpret_cast<const unsigned char*>(&v);
    out.push_back({f.name == nullptr ? "" : f.name, static_cast<std::size_t>(at - base), sizeof(T), f.mirror, f.codes,
                   std::is_enum_v<T>});
  });
  return out;
}

template <class Model>
class StateDescription : public ::testing::Test {};
template <class Named> struct WithExtras;
template <class... C>
struct WithExtras<std::tuple<C...>> {
  using types = ::testing::Types<typename C::template law<double>..., Plain, BondOnly, FullFloat>;
  static std::string name(int i) {
    const std::vector<std::string> names = {C::name..., "plain", "bond_only", "full_float"};
    return names[std::size_t(i)];
  }
};
using Compositions = WithExtras<named::List>::types;
/// Readable test names (and the third macro argument that clang's -Wpedantic wants).
struct CompositionName {
  template <class T>
  static std::string GetName(int i) { return WithExtras<named::List>::name(i); }
};
TYPED_TEST_SUITE(StateDescription, Compositions, CompositionName);

TYPED_TEST(StateDescription, FieldsAreTheExpectedOnesInOrderWithUniqueNames) {
  using State = typename TypeParam::State;
  State s{};
  const auto fields = walk(s);
  std::vector<std::string> names;
  std::set<std::string> unique;
  for (const Field& f : fields) {
    EXPECT_FALSE(f.name.empty());
    EXPECT_TRUE(unique.insert(f.name).second) << "duplicate field " << f.name;
    names.push_back(f.name);
  }
  EXPECT_EQ(names, expected_fields<TypeParam>());
  // The const walk visits the same fields.
  const State& cs = s;
  EXPECT_EQ(walk(cs).size(), fields.size());
}

TYPED_TEST(StateDescription, FieldsTileTheStateUpToPadding) {
  using State = typename TypeParam::State;
  State s;
  std::memset(static_cast<void*>(&s), 0, sizeof s);
  const auto fields = walk(s);
  ASSERT_FALSE(fields.empty());
  // Inside the struct, pairwise disjoint.
  std::size_t sum = 0;
  for (std::size_t a = 0; a < fields.size(); ++a) {
    EXPECT_LE(fields[a].offset + fields[a].size, sizeof(State)) << fields[a].name;
    sum += fields[a].size;
    for (std::size_t b = a + 1; b < fields.size(); ++b) {
      const bool disjoint = fields[a].offset + fields[a].size <= fields[b].offset ||
                            fields[b].offset + fields[b].size <= fields[a].offset;
      EXPECT_TRUE(disjoint) << fields[a].name << " overlaps " << fields[b].name;
    }
  }
  // Write 0xAB to every field byte through the visitor into the zero-filled state.
  thmc::for_each_field(s, [](const thmc::FieldInfo&, auto& v) { std::memset(static_cast<void*>(&v), 0xAB, sizeof v); });
  const auto* bytes = reinterpret_cast<const unsigned char*>(&s);
  std::size_t written = 0, run = 0, longest_run = 0;
  for (std::size_t i = 0; i < sizeof(State); ++i) {
    if (bytes[i] == 0xAB) {
      ++written;
      run = 0;
    } else {
      EXPECT_EQ(bytes[i], 0u);
      longest_run = std::max(longest_run, ++run);
    }
  }
  EXPECT_EQ(written, sum);  // every field byte written once: disjoint and inside
  EXPECT_LE(sum, sizeof(State));
  // What is left is padding: each untouched run is shorter than the struct's alignment (alignment
  // padding before a member or at the end of a base is < its alignment <= alignof(State)), and the
  // total is below alignof(State) per field.
  EXPECT_LT(longest_run, alignof(State)) << "an unvisited field?";
  EXPECT_LT(sizeof(State) - sum, alignof(State) * fields.size());
  EXPECT_TRUE(std::is_trivially_copyable_v<State>);
}

/// Fills every field with a distinct non-zero value (enums: a valid non-zero code).
template <class State>
void fill(State& s) {
  int k = 0;
  thmc::for_each_field(s, [&](const thmc::FieldInfo& f, auto& v) {
    using T = std::remove_cv_t<std::remove_reference_t<decltype(v)>>;
    ++k;
    if constexpr (std::is_floating_point_v<T>) {
      v = static_cast<T>((k % 2 ? 1 : -1) * (1.25 + 0.5 * k));
    } else if constexpr (std::is_enum_v<T>) {
      v = static_cast<T>(f.codes - 1);
    } else if constexpr (std::is_integral_v<T>) {
      v = static_cast<T>(1000 + k);
    } else {
      using R = decltype(v.x);
      v = {static_cast<R>(0.5 + k), static_cast<R>(-0.25 - k), static_cast<R>(2.0 * k)};
    }
  });
}

TYPED_TEST(StateDescription, MirroredTwiceIsTheIdentityBitForBit) {
  using State = typename TypeParam::State;
  State s{};
  fill(s);
  const State twice = thmc::mirrored(thmc::mirrored(s));
  const auto fields = walk(s);
  const auto* a = reinterpret_cast<const unsigned char*>(&s);
  const auto* b = reinterpret_cast<const unsigned char*>(&twice);
  for (const Field& f : fields) EXPECT_EQ(std::memcmp(a + f.offset, b + f.offset, f.size), 0) << f.name;
}

TYPED_TEST(StateDescription, MirroredNegatesExactlyTheVectorsOnSphereI) {
  using State = typename TypeParam::State;
  State s{};
  fill(s);
  const State m = thmc::mirrored(s);
  State expected = s;
  // The independent definition: negate exactly the listed fields, by hand.
  thmc::for_each_field(expected, [](const thmc::FieldInfo& f, auto& v) {
    using T = std::remove_cv_t<std::remove_reference_t<decltype(v)>>;
    if (kNegated.count(f.name) == 0) return;
    if constexpr (std::is_floating_point_v<T>) {
      v = -v;
    } else if constexpr (!std::is_enum_v<T> && !std::is_integral_v<T>) {
      v.x = -v.x;
      v.y = -v.y;
      v.z = -v.z;
    } else {
      ADD_FAILURE() << f.name << " listed as negated but not a real or vector field";
    }
  });
  const auto fields = walk(s);
  const auto* got = reinterpret_cast<const unsigned char*>(&m);
  const auto* want = reinterpret_cast<const unsigned char*>(&expected);
  const auto* orig = reinterpret_cast<const unsigned char*>(&s);
  for (const Field& f : fields) {
    EXPECT_EQ(std::memcmp(got + f.offset, want + f.offset, f.size), 0) << f.name;
    const bool negated = kNegated.count(f.name) != 0;
    EXPECT_EQ(f.mirror == thmc::Mirror::negate, negated) << f.name;
    // A negated field really changed (its values are non-zero); a kept one did not.
    EXPECT_EQ(std::memcmp(got + f.offset, orig + f.offset, f.size) != 0, negated) << f.name;
  }
}

TYPED_TEST(StateDescription, EnumFieldsCarryTheirCodeCount) {
  using State = typename TypeParam::State;
  State s{};
  for (const Field& f : walk(s)) {
    if (f.name == "bond_status") {
      EXPECT_EQ(f.codes, 3);  // none, intact, broken
    } else if (f.name == "failure_side") {
      EXPECT_EQ(f.codes, 2);  // tension, compression
    } else if (f.name == "failure_term") {
      EXPECT_EQ(f.codes, 4);  // normal, shear, rolling, twisting
    } else {
      EXPECT_FALSE(f.is_enum) << f.name;
    }
    if (f.is_enum) {
      EXPECT_GT(f.codes, 0) << f.name;
    }
  }
}

// ---- the i <-> j swap: the law seen from the other sphere ----

thmc::PairKinematics<double> swapped(const thmc::PairKinematics<double>& k) {
  return {k.position_j, k.position_i, k.velocity_j, k.velocity_i, k.angular_velocity_j, k.angular_velocity_i,
          k.radius_j, k.radius_i};
}

void expect_vec_near(const thmc::Vec3<double>& got, const thmc::Vec3<double>& want, double rel, const char* what,
                     int step) {
  const double tol = rel * thmc::norm(want) + 1e-300;
  EXPECT_NEAR(got.x, want.x, tol) << what << " step " << step;
  EXPECT_NEAR(got.y, want.y, tol) << what << " step " << step;
  EXPECT_NEAR(got.z, want.z, tol) << what << " step " << step;
}

/// Field by field, reals and vectors to `rel` of their magnitude, codes exactly.
template <class State>
void expect_state_near(const State& got, const State& want, double rel, int step) {
  State g = got;
  const auto fields = walk(g);
  std::size_t index = 0;
  thmc::for_each_field(want, [&](const thmc::FieldInfo& f, const auto& w) {
    using T = std::remove_cv_t<std::remove_reference_t<decltype(w)>>;
    T value;
    std::memcpy(static_cast<void*>(&value), reinterpret_cast<const unsigned char*>(&got) + fields[index++].offset,
                sizeof value);
    if constexpr (std::is_floating_point_v<T>) {
      EXPECT_NEAR(value, w, rel * std::fabs(w) + 1e-300) << f.name << " step " << step;
    } else if constexpr (std::is_enum_v<T> || std::is_integral_v<T>) {
      EXPECT_EQ(value, w) << f.name << " step " << step;
    } else {
      expect_vec_near(value, w, rel, f.name, step);
    }
  });
}

template <class Model>
void swap_check(const typename Model::Parameters& p) {
  // A bonded, overlapping pair of unequal spheres, loaded in every mode: both parts active.
  const double ri = 1e-4, rj = 1.6e-4, dt = 1e-8;
  thmc::PairKinematics<double> k{};
  k.position_i = {1e-5, -2e-5, 3e-5};
  const thmc::Vec3<double> dir = thmc::Vec3<double>{2, -1, 2} * (1.0 / 3.0);
  k.position_j = k.position_i + dir * (ri + rj - 2e-7);
  k.velocity_i = {0.01, 0.02, -0.005};
  k.velocity_j = {-0.004, 0.01, 0.012};
  k.angular_velocity_i = {30, -20, 50};
  k.angular_velocity_j = {-10, 40, 15};
  k.radius_i = ri;
  k.radius_j = rj;
  const auto b = thmc_test::test_bond(2e5, 1e-4, 5.0, 50.0, 9e-5);  // strong: stays intact
  typename Model::State s = Model::create_bond(typename Model::State{}, b, 1e9);
  for (int n = 0; n < 20; ++n) {  // load it
    s = Model::step(p, s, k, dt, n).state;
    k.position_i += k.velocity_i * dt;
    k.position_j += k.velocity_j * dt;
  }
  ASSERT_TRUE(Model::bonded(s));
  ASSERT_LT(thmc::surface_gap(k.position_i, k.position_j, ri, rj), 0.0);
  // Two chains from here: (i, j) with s, and (j, i) with mirrored(s).
  typename Model::State a = s, m = thmc::mirrored(s);
  for (int n = 20; n < 60; ++n) {
    const auto ra = Model::step(p, a, k, dt, n);
    const auto rm = Model::step(p, m, swapped(k), dt, n);
    ASSERT_TRUE(Model::bonded(ra.state));
    ASSERT_GT(thmc::norm(ra.forces.bond_force_i), 0.0);
    ASSERT_GT(thmc::norm(ra.forces.torque_i), 0.0);
    expect_vec_near(rm.forces.force_i, -ra.forces.force_i, 1e-12, "force_i", n);
    expect_vec_near(rm.forces.bond_force_i, -ra.forces.bond_force_i, 1e-12, "bond_force_i", n);
    expect_vec_near(rm.forces.torque_i, ra.forces.torque_j, 1e-12, "torque_i", n);
    expect_vec_near(rm.forces.torque_j, ra.forces.torque_i, 1e-12, "torque_j", n);
    expect_state_near(rm.state, thmc::mirrored(ra.state), 1e-12, n);
    a = ra.state;
    m = rm.state;
    k.position_i += k.velocity_i * dt;
    k.position_j += k.velocity_j * dt;
    k.velocity_i += thmc::Vec3<double>{1e-3, -2e-3, 5e-4};  // the load changes direction over time
  }
}

TEST(Mirror, SwappingIAndJMirrorsForcesAndStateLinear) {
  thmc::ContactParameters<double> p{};
  p.particle.friction = 0.8;
  swap_check<Full>(p);
}

TEST(Mirror, SwappingIAndJMirrorsForcesAndStateHertzMindlin) {
  HertzBond::Parameters p{};
  p.particle.friction = 0.8;
  swap_check<HertzBond>(p);
}

// ---- parameter tables ----

struct BadValue {
  std::string parameter;  // the qualified name the error must carry
  double value;
  std::string requirement;
};

template <class Params>
void expect_rejected(const BadValue& bad) {
  SCOPED_TRACE(bad.parameter);
  bool found = false;
  for (const auto& e : thmc::parameter_table<Params>()) {
    if (std::string(thmc::ParameterTable<Params>::prefix) + e.name != bad.parameter) continue;
    found = true;
    Params p{};
    p.*(e.member) = bad.value;
    thmc_test::expect_invalid([&] { thmc::validate(p); }, bad.parameter, bad.requirement);
  }
  EXPECT_TRUE(found) << "no table entry " << bad.parameter;
}

TEST(ParameterTables, NamesAreUniqueAndTheDefaultsAreValid) {
  auto check = [](auto params_tag, const std::vector<std::string>& expected) {
    using P = decltype(params_tag);
    std::vector<std::string> names;
    const P defaults{};
    for (const auto& e : thmc::parameter_table<P>()) {
      names.push_back(std::string(thmc::ParameterTable<P>::prefix) + e.name);
      EXPECT_TRUE(e.range.contains(defaults.*(e.member))) << e.name;
      EXPECT_NE(std::string(e.meaning), "") << e.name;
    }
    EXPECT_EQ(names, expected);
    EXPECT_NO_THROW(thmc::validate(defaults));
  };
  check(thmc::ParticleParameters<double>{},
        {"particle.youngs_modulus", "particle.stiffness_ratio", "particle.rolling_coefficient",
         "particle.crushing_coefficient", "particle.friction"});
  check(thmc::BondParameters<double>{},
        {"bond.radius_multiplier", "bond.critical_slenderness", "bond.slenderness_floor", "bond.poisson_ratio"});
  check(thmc::HertzMindlinParameters<double>{},
        {"particle.youngs_modulus", "particle.poisson_ratio", "particle.rolling_coefficient",
         "particle.crushing_coefficient", "particle.friction"});
}

TEST(ParameterTables, ParticleParametersOutOfRangeAndNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using P = thmc::ParticleParameters<double>;
  for (const BadValue& b : std::vector<BadValue>{
           {"particle.youngs_modulus", 0.0, "must be > 0"},
           {"particle.youngs_modulus", -1e8, "must be > 0"},
           {"particle.youngs_modulus", nan, "must be finite"},
           {"particle.youngs_modulus", HUGE_VAL, "must be finite"},
           {"particle.stiffness_ratio", 0.0, "must be > 0"},
           {"particle.rolling_coefficient", 0.0, "must be in (0, 1]"},
           {"particle.rolling_coefficient", 1.01, "must be in (0, 1]"},
           {"particle.rolling_coefficient", nan, "must be finite"},
           {"particle.crushing_coefficient", -0.5, "must be >= 0"},
           {"particle.friction", -0.1, "must be >= 0"},
           {"particle.friction", nan, "must be finite"},
       })
    expect_rejected<P>(b);
  // The closed ends are accepted.
  P edge{};
  edge.rolling_coefficient = 1.0;
  edge.crushing_coefficient = 0.0;
  edge.friction = 0.0;
  EXPECT_NO_THROW(thmc::validate(edge));
}

TEST(ParameterTables, BondParametersOutOfRangeAndNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using P = thmc::BondParameters<double>;
  for (const BadValue& b : std::vector<BadValue>{
           {"bond.radius_multiplier", 0.0, "must be in (0, 1]"},
           {"bond.radius_multiplier", 1.5, "must be in (0, 1]"},
           {"bond.radius_multiplier", -0.2, "must be in (0, 1]"},
           {"bond.radius_multiplier", nan, "must be finite"},
           {"bond.critical_slenderness", -1e-3, "must be >= 0"},
           {"bond.critical_slenderness", nan, "must be finite"},
           {"bond.slenderness_floor", 0.0, "must be > 0"},
           {"bond.poisson_ratio", 0.6, "must be in (-1, 0.5]"},
           {"bond.poisson_ratio", -1.0, "must be in (-1, 0.5]"},
           {"bond.poisson_ratio", nan, "must be finite"},
       })
    expect_rejected<P>(b);
  P edge{};
  edge.radius_multiplier = 1.0;
  edge.critical_slenderness = 0.0;
  edge.poisson_ratio = 0.5;
  EXPECT_NO_THROW(thmc::validate(edge));
}

TEST(ParameterTables, ContactParametersNameEachPartsFields) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using P = thmc::ContactParameters<double>;
  // The bond part's table through the composed parameters: the whole message (parameter, shortest
  // value, requirement).
  P p{};
  p.bond.poisson_ratio = 0.5;
  EXPECT_NO_THROW(thmc::validate(p));
  p.bond.poisson_ratio = 0.6;
  try {
    thmc::validate(p);
    ADD_FAILURE() << "no exception";
  } catch (const thmc::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "thmc: invalid bond.poisson_ratio = 0.6 (must be in (-1, 0.5])");
    EXPECT_EQ(static_cast<double>(e.value()), 0.6);
  }
  // A law without a bond part has no bond parameters; the full ones convert to it.
  using ParticleOnlyParameters = thmc::ContactModel<double, thmc::feature::particle_only>::Parameters;
  static_assert(sizeof(ParticleOnlyParameters) == sizeof(thmc::ParticleParameters<double>));
  P full{};
  full.particle.friction = 0.3;
  const ParticleOnlyParameters converted = full;
  EXPECT_EQ(converted.particle.friction, 0.3);
  // The particle part's table is checked through the composed parameters, with its prefix.
  P q{};
  q.particle.friction = nan;
  thmc_test::expect_invalid([&] { thmc::validate(q); }, "particle.friction", "must be finite");
  q = P{};
  q.particle.youngs_modulus = -7e8;
  thmc_test::expect_invalid([&] { thmc::validate(q); }, "particle.youngs_modulus", "-7e+08 Pa (must be > 0)");
  // Float parameters name the same fields.
  thmc::ContactParameters<float> f{};
  f.particle.rolling_coefficient = 2.0f;
  thmc_test::expect_invalid([&] { thmc::validate(f); }, "particle.rolling_coefficient", "must be in (0, 1]");
}

}  // namespace

// The records a host reads and writes beside the state (the environment, the hydrate properties,
// a contact's stiffnesses) are described too: every member once, in declaration order, with its
// unit; no byte of the record is left out but padding.
template <class Record>
void expect_described(const std::vector<std::string>& names, const std::vector<std::string>& units) {
  Record r{};
  const auto fields = walk(r);
  std::vector<std::string> got_names, got_units;
  std::size_t last_end = 0;
  for (const Field& f : fields) {
    got_names.push_back(f.name);
    EXPECT_GE(f.offset, last_end) << f.name << ": not in declaration order";
    EXPECT_LE(f.offset - last_end, sizeof(double) - 1) << "more than padding undescribed before " << f.name;
    last_end = f.offset + f.size;
  }
  thmc::for_each_field(r, [&](const thmc::FieldInfo& f, const auto&) { got_units.emplace_back(f.unit); });
  EXPECT_EQ(got_names, names);
  EXPECT_EQ(got_units, units);
  EXPECT_LE(sizeof(Record) - last_end, sizeof(double) - 1) << "more than padding undescribed at the end";
}

TEST(RecordDescription, EnvironmentHydrateOptionsPropertiesAndStiffness) {
  expect_described<thmc::Environment<double>>({"temperature", "pore_pressure", "salinity"}, {"K", "Pa", "wt%"});
  expect_described<thmc::HydrateProperties<double>>(
      {"youngs_modulus", "compressive_strength", "tensile_strength", "stability_distance", "zone"},
      {"Pa", "Pa", "Pa", "", ""});
  expect_described<thmc::ContactStiffness<float>>({"normal", "shear", "rolling", "twisting"},
                                                  {"N/m", "N/m", "N m/rad", "N m/rad"});
  expect_described<thmc::SizeEffect<double>>({"kind", "alpha", "weibull_modulus", "reference_volume"},
                                             {"", "", "", "m^3"});
  // HydrateOptions as a whole: its size effect nested, with qualified names.
  expect_described<thmc::HydrateOptions<double>>(
      {"normalisation", "size_effect.kind", "size_effect.alpha", "size_effect.weibull_modulus",
       "size_effect.reference_volume", "tensile_solver"},
      {"", "", "", "", "m^3", ""});
  thmc::HydrateOptions<double> options{};
  thmc::for_each_field(options, [](const thmc::FieldInfo& f, auto& v) {  // written through the walk
    using V = std::remove_reference_t<decltype(v)>;
    if constexpr (std::is_floating_point_v<V>) {
      if (std::string(f.name) == "size_effect.alpha") v = 12.5;
    } else if constexpr (std::is_enum_v<V>) {
      if constexpr (std::is_same_v<V, thmc::TensileSolver>) v = thmc::TensileSolver::brent;
      EXPECT_EQ(f.codes, std::string(f.name) == "size_effect.kind" ? 2 : std::string(f.name) == "normalisation" ? 3 : 4)
          << f.name;
    }
  });
  EXPECT_EQ(options.size_effect.alpha, 12.5);
  EXPECT_EQ(options.tensile_solver, thmc::TensileSolver::brent);
  int zone_codes = -1;
  const thmc::HydrateProperties<double> h{};
  thmc::for_each_field(h, [&](const thmc::FieldInfo& f, const auto&) {
    if (std::string(f.name) == "zone") zone_codes = f.codes;
  });
  EXPECT_EQ(zone_codes, 3);
}

// "Did you mean": a typo away, or the same name in another group or without its group.
TEST(Names, ClosestNameForATypoOrAnotherGroup) {
  const std::vector<std::string> names = {"particle.friction", "particle.youngs_modulus", "bond.poisson_ratio"};
  EXPECT_EQ(thmc::closest_name("particle.frcition", names), "particle.friction");
  EXPECT_EQ(thmc::closest_name("friction", names), "particle.friction");
  EXPECT_EQ(thmc::closest_name("hydrate.poisson_ratio", names), "bond.poisson_ratio");
  EXPECT_EQ(thmc::closest_name("temperature", names), "");
  const auto table = thmc::parameter_table<thmc::BondParameters<double>>();
  EXPECT_EQ(thmc::qualified_name(table[0]), std::string("bond.") + table[0].name);
}
