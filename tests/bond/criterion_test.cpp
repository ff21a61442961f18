// The failure criterion is a policy of the bond part: a second criterion, written here as a user
// would, runs through the scalar law and the batch alike, and its modes name the state's codes and
// the hosts' breakage tallies (thmc::BreakageCountsOf).
#include <thmc/batch.hpp>
#include <thmc/bond.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "support/pair_motion.hpp"
#include "support/same_fields.hpp"

// A tension cut-off: the bond breaks when F_n <= -R_nt (normal) or when |F_s| >= R_nt (shear),
// whatever the moments; one side only.
enum class CutoffSide : thmc::Code { tension };
enum class CutoffTerm : thmc::Code { normal, shear };

template <>
struct thmc::EnumTable<CutoffSide> {
  static constexpr const char* name = "CutoffSide";
  static constexpr const char* doc = "";
  static constexpr std::array<EnumName<CutoffSide>, 1> values{{{"tension", CutoffSide::tension}}};
};
template <>
struct thmc::EnumTable<CutoffTerm> {
  static constexpr const char* name = "CutoffTerm";
  static constexpr const char* doc = "";
  static constexpr std::array<EnumName<CutoffTerm>, 2> values{{{"normal", CutoffTerm::normal}, {"shear", CutoffTerm::shear}}};
};

namespace {

struct TensionCutoff {
  using Side = CutoffSide;
  using Term = CutoffTerm;
  template <class L>
  static thmc::lane::mask_t<L> broken(const thmc::BondLoads<L>& f, const thmc::BondResistances<L>& r) noexcept {
    return !(f.normal_force > -r.tensile) || !(f.shear_squared < r.tensile * r.tensile);
  }
  template <class Real>
  static thmc::FailureMode<Side, Term> mode(const thmc::BondLoads<Real>& f, const thmc::BondResistances<Real>& r) noexcept {
    return {Side::tension, f.normal_force > -r.tensile ? Term::shear : Term::normal};
  }
};

using Cutoff = thmc::ContactLaw<double, thmc::LinearParticle<double, true, true>,
                                thmc::HydrateBond<double, true, true, false, TensionCutoff>>;
using Elliptic = thmc::ContactModel<double, thmc::feature::full>;

using thmc_test::same_fields;

TEST(FailureCriterion, ItsModesNameTheTalliesAndTheStateCodes) {
  using Counts = thmc::BreakageCountsOf<TensionCutoff>;
  static_assert(Counts::sides == 1 && Counts::terms == 2 && Counts::modes == 2);
  EXPECT_EQ(Counts::mode_name(0), "tension_normal");
  EXPECT_EQ(Counts::mode_name(1), "tension_shear");
  static_assert(thmc::BreakageCounts::modes == 8);
  EXPECT_EQ(thmc::BreakageCounts::mode_name(5), "compression_shear");
  // The state's code fields take their counts from the criterion's tables.
  int side_codes = -1, term_codes = -1;
  Cutoff::State s{};
  thmc::for_each_field(s, [&](const thmc::FieldInfo& f, const auto&) {
    if (std::string(f.name) == "failure_side") side_codes = f.codes;
    if (std::string(f.name) == "failure_term") term_codes = f.codes;
  });
  EXPECT_EQ(side_codes, 1);
  EXPECT_EQ(term_codes, 2);
}

// A bond pulled apart at constant speed: the cut-off breaks it at the first step whose extension
// reaches R_nt / K_nb (counted here from the positions), eq. 5 at its own tip F_n = -R_nt too; a
// shear load below R_nt leaves the cut-off bond intact where eq. 5 (0.145 sqrt(S) at F_n = 0) breaks.
TEST(FailureCriterion, TheCutoffBreaksWhereItsOwnRuleSays) {
  const thmc::ContactParameters<double> p{};
  const Cutoff::Parameters pc = p;
  const double r = 1e-4, dt = 1e-8, v = 1e-2;
  const thmc::BondProperties<double> b = thmc_test::test_bond(2e5, 1e-4, 0.2, 0.5);
  auto k = thmc_test::pair_at(r, r, 2 * r + 2e-6);
  k.velocity_j = {v, 0, 0};
  Cutoff::StepResult out = Cutoff::step(pc, Cutoff::create_bond(Cutoff::State{}, b), k, 0.0, 0);
  const double gap0 = thmc::surface_gap(k.position_i, k.position_j, r, r);
  thmc::BreakageCountsOf<TensionCutoff> counts;
  long broke_at = -1, expected = -1;
  for (long i = 1; i < 100000 && broke_at < 0; ++i) {
    thmc_test::drift(k, dt);
    const Cutoff::State before = out.state;
    out = Cutoff::step(pc, before, k, dt, i);
    const double extension = thmc::surface_gap(k.position_i, k.position_j, r, r) - gap0;
    if (expected < 0 && !(-b.normal_stiffness * extension > -b.tensile_resistance)) expected = i;
    counts.add(thmc::bond_event<Cutoff>(before, out.state));
    if (out.state.bond_status == thmc::BondStatus::broken) broke_at = i;
  }
  ASSERT_GT(expected, 10);
  EXPECT_EQ(broke_at, expected);
  EXPECT_EQ(out.state.failure_term, CutoffTerm::normal);
  EXPECT_EQ(counts.mode(0), 1);
  EXPECT_EQ(counts.total(), 1);

  // Shear at a constant bond force: F_s between eq. 5's shear resistance and R_nt.
  const double rs = thmc::shear_resistance(0.0, thmc::BondResistances<double>{b.tensile_resistance,
                                                                              b.compressive_resistance, b.bond_radius});
  ASSERT_LT(rs, b.tensile_resistance);
  Cutoff::State c = Cutoff::create_bond(Cutoff::State{}, b);
  Elliptic::State e = Elliptic::create_bond(Elliptic::State{}, b);
  auto at_rest = thmc_test::pair_at(r, r, 2 * r + 2e-6);
  c = Cutoff::step(pc, c, at_rest, 0.0, 0).state;
  e = Elliptic::step(p, e, at_rest, 0.0, 0).state;
  c.bond_shear_force = e.bond_shear_force = {0, 0.5 * (rs + b.tensile_resistance), 0};
  EXPECT_EQ(Cutoff::step(pc, c, at_rest, dt, 1).state.bond_status, thmc::BondStatus::intact);
  const Elliptic::State broken = Elliptic::step(p, e, at_rest, dt, 1).state;
  EXPECT_EQ(broken.bond_status, thmc::BondStatus::broken);
  EXPECT_EQ(broken.failure_term, thmc::FailureTerm::shear);
}

// The batch runs the criterion over lanes: bit-identical to the scalar law, breaking lanes included.
TEST(FailureCriterion, BatchEqualsScalarToTheBit) {
  using Batch = thmc::batch::LawBatch<Cutoff>;
  const Cutoff::Parameters p = thmc::ContactParameters<double>{};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t n = 37;
  const double r = 1e-4, dt = 1e-8;
  std::vector<Cutoff::State> scalar(n), batched(n);
  std::vector<thmc::PairKinematics<double>> kin(n);
  const thmc::BondProperties<double> b = thmc_test::test_bond(2e5, 1e-4, 0.2, 0.5);
  for (std::size_t c = 0; c < n; ++c) {
    const thmc::Vec3<double> axis{u(rng), u(rng), 1.0};
    kin[c] = thmc_test::pair_at(r, r, 2 * r + 1e-6 * (1 + u(rng)), axis * (1.0 / thmc::norm(axis)));
    kin[c].velocity_j = {0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)};
    kin[c].angular_velocity_i = {100 * u(rng), 100 * u(rng), 100 * u(rng)};
    scalar[c] = batched[c] = Cutoff::create_bond(Cutoff::State{}, b);
  }
  std::vector<thmc::ContactForces<double>> forces(n);
  std::size_t broken = 0;
  for (int step = 0; step < 400; ++step) {
    Batch::update(p, batched.data(), kin.data(), n, step == 0 ? 0.0 : dt, step, forces.data());
    for (std::size_t c = 0; c < n; ++c) {
      const thmc::ContactForces<double> f = Cutoff::update(p, scalar[c], kin[c], step == 0 ? 0.0 : dt, step);
      ASSERT_EQ(std::memcmp(&f, &forces[c], sizeof f), 0) << "contact " << c << " step " << step;
      ASSERT_TRUE(same_fields(scalar[c], batched[c])) << "contact " << c << " step " << step;
      thmc_test::drift(kin[c], dt);
    }
  }
  for (const Cutoff::State& s : scalar) broken += s.bond_status == thmc::BondStatus::broken;
  EXPECT_GT(broken, 0u);
  EXPECT_LT(broken, n);
}

}  // namespace
