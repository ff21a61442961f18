// Hydrate saturation (eq. 14) and the S_MH -> lambda solver, against the Monte Carlo volumes and the
// lambda = 0.9 check value of docs/physics.md section 3, independent re-evaluation of every solver answer,
// and counted passes over the pairs.
#include <thmc/bond/saturation.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/expect_invalid.hpp"

// Counts heap allocations while enabled (the evaluation must not allocate). The replacement pair
// is malloc/free on both sides; GCC cannot see that through the inlined standard allocator.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
namespace {
bool g_count_allocations = false;
long g_allocations = 0;
}  // namespace
void* operator new(std::size_t size) {
  if (g_count_allocations) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using Pair = thmc::ParticlePair<double>;
using thmc::RadiusMultiplierStatus;
const double kPi = 3.141592653589793238462643383279502884;

// Forward iterator over pairs that counts the passes (dereferences of the first element).
struct CountingIterator {
  const Pair* p;
  const Pair* first;
  int* passes;
  const Pair& operator*() const {
    if (p == first) ++*passes;
    return *p;
  }
  CountingIterator& operator++() {
    ++p;
    return *this;
  }
  bool operator!=(const CountingIterator& o) const { return p != o.p; }
};

// A synthetic packing: radii in [0.6, 1.4] x 0.1 mm, gaps from -3% to +15% of the smaller radius,
// across the creation threshold m_cri w_MH = 0.1 lambda min(r) (m_cri = 0.05), so the bonded set
// grows with lambda. Portable uniform numbers from the 64-bit Mersenne twister.
std::vector<Pair> synthetic_packing(int n, double gap_lo = -0.03, double gap_hi = 0.15) {
  std::mt19937_64 rng(20240611);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<Pair> pairs;
  for (int i = 0; i < n; ++i) {
    const double r1 = (0.6 + 0.8 * uniform()) * 1e-4, r2 = (0.6 + 0.8 * uniform()) * 1e-4;
    const double g = (gap_lo + (gap_hi - gap_lo) * uniform()) * std::fmin(r1, r2);
    pairs.push_back({r1, r2, g});
  }
  return pairs;
}
double packing_void_volume(int n) { return n * 4.0 / 3.0 * kPi * 1e-12; }

TEST(Saturation, SumsTheMonteCarloVolumesOfTheBondedPairs) {
  // Five lambda = 0.9 Monte Carlo pairs of docs/physics.md section 3 (r1 = 1 m, min r = 1 so lambda = R_b),
  // one pair too far to bond (g = 0.2 > m_cri w = 0.06 * 1.8 = 0.108) and one so deep in overlap that
  // its lens is wider than the bond (g = -1.5 < -(h1 + h2) = -1.128): it bonds with no volume.
  const std::vector<Pair> pairs = {{1, 1, 0.09}, {1, 1, 0},  {1, 1, -0.1}, {1, 1, -0.5},
                                   {1, 2, -0.3}, {1, 1, 0.2}, {1, 1, -1.5}};
  const double mc_sum = 1.47652 + 1.24750 + 1.00848 + 0.33513 + 0.30623;
  const double void_volume = 10;
  const auto s = thmc::hydrate_saturation(pairs, void_volume, 0.9, 0.06);
  EXPECT_EQ(s.bonded_pairs, 6u);
  EXPECT_NEAR(s.hydrate_volume, mc_sum, 5 * 0.5e-5);  // each value to its printed 5 decimals
  EXPECT_NEAR(s.saturation, mc_sum / void_volume, 5 * 0.5e-5 / void_volume);
  const auto t = thmc::hydrate_saturation(pairs.data(), pairs.data() + pairs.size(), void_volume, 0.9, 0.06);
  EXPECT_EQ(t.saturation, s.saturation);
  // With m_cri = 0 the open pair (g = 0.09) no longer bonds.
  const auto u = thmc::hydrate_saturation(pairs, void_volume, 0.9, 0.0);
  EXPECT_EQ(u.bonded_pairs, 5u);
  EXPECT_NEAR(u.hydrate_volume, mc_sum - 1.47652, 4 * 0.5e-5);
  EXPECT_EQ(thmc::hydrate_saturation(std::vector<Pair>{}, 1.0, 0.9, 0.05).saturation, 0.0);
}

TEST(Saturation, CheckValueLambda09EqualSpheresAtContact) {
  // e = 1: V_V = e * N_p * (4/3) pi r^3; Z_b bonds per particle: N_p Z_b / 2 pairs, all at g = 0.
  const int particles = 1000, bonds_per_particle = 6;
  const double r = 1e-4, e = 1.0;
  const double void_volume = e * particles * 4.0 / 3.0 * kPi * r * r * r;
  const std::vector<Pair> pairs(particles * bonds_per_particle / 2, Pair{r, r, 0.0});
  const auto s = thmc::hydrate_saturation(pairs, void_volume, 0.9, 0.05);
  EXPECT_EQ(s.bonded_pairs, pairs.size());
  const double per_bond = s.saturation / bonds_per_particle;
  EXPECT_NEAR(per_bond, 0.149, 0.0005);  // docs/physics.md: S_MH = 0.149 Z_b
  // Sharper: the Monte Carlo volume 1.24750 r^3 gives S_MH / Z_b = 1.24750 / (2 (4/3) pi) = 0.148909.
  EXPECT_NEAR(per_bond, 1.24750 / (8 * kPi / 3), 0.5e-5 / (8 * kPi / 3));

  // The inverse: the target built from the Monte Carlo volume gives back lambda = 0.9
  // (dlnV/dlambda ~ 5 here, so the MC rounding moves lambda by < 3e-7).
  const double target = bonds_per_particle * 1.24750 / (8 * kPi / 3);
  const auto sol = thmc::solve_radius_multiplier(pairs, void_volume, target, 0.05, 1e-12, 100);
  EXPECT_EQ(sol.status, RadiusMultiplierStatus::converged);
  EXPECT_NEAR(sol.lambda, 0.9, 2e-6);
  EXPECT_NEAR(sol.achieved_saturation, target, 1e-12);
  EXPECT_LT(sol.iterations, 15);  // smooth, no jumps: Brent converges fast
  // The paper's S_MH = 40% at lambda = 0.9 and e = 1 then means Z_b = 0.40 / 0.1489 = 2.69 bonds per particle.
}

TEST(Solver, HitsAchievableTargetsOnASyntheticPacking) {
  const int n = 3000;
  const std::vector<Pair> pairs = synthetic_packing(n);
  const double void_volume = packing_void_volume(n), m_cri = 0.05, tol = 1e-10;
  std::size_t last_bonded = 0;
  for (double lambda0 : {0.25, 0.5, 0.8, 0.95}) {
    const auto at = thmc::hydrate_saturation(pairs, void_volume, lambda0, m_cri);
    EXPECT_GT(at.bonded_pairs, last_bonded + 100) << "the bonded set must grow with lambda";
    last_bonded = at.bonded_pairs;

    int passes = 0;
    const CountingIterator first{pairs.data(), pairs.data(), &passes}, last{pairs.data() + n, pairs.data(), &passes};
    const auto r = thmc::solve_radius_multiplier(first, last, void_volume, at.saturation, m_cri, tol, 200);
    EXPECT_EQ(r.status, RadiusMultiplierStatus::converged) << lambda0;
    EXPECT_EQ(passes, r.iterations + 1) << "one validation pass, then one pass per reported iteration";
    EXPECT_LT(r.iterations, 80);
    // Independent re-evaluation at the answer.
    const auto check = thmc::hydrate_saturation(pairs, void_volume, r.lambda, m_cri);
    EXPECT_EQ(check.saturation, r.achieved_saturation);
    EXPECT_EQ(check.bonded_pairs, r.bonded_pairs);
    EXPECT_LE(std::fabs(check.saturation - at.saturation), tol);
    // S_MH is strictly increasing: the answer sits next to lambda0.
    EXPECT_NEAR(r.lambda, lambda0, 1e-6);
    EXPECT_LE(r.lambda_below, r.lambda);
    EXPECT_GE(r.lambda_above, r.lambda);
  }
  EXPECT_LT(last_bonded, thmc::hydrate_saturation(pairs, void_volume, 1.0, m_cri).bonded_pairs);
}

TEST(Solver, ArbitraryTargetsConvergeOrAreReportedInsideAJump) {
  const int n = 2000;
  const std::vector<Pair> pairs = synthetic_packing(n);
  const double void_volume = packing_void_volume(n), m_cri = 0.05, tol = 1e-13;
  const double s_max = thmc::hydrate_saturation(pairs, void_volume, 1.0, m_cri).saturation;
  int converged = 0, jumps = 0;
  for (int k = 1; k <= 24; ++k) {
    const double target = s_max * k / 25.0;
    int passes = 0;
    const CountingIterator first{pairs.data(), pairs.data(), &passes}, last{pairs.data() + n, pairs.data(), &passes};
    const auto r = thmc::unchecked::solve_radius_multiplier(first, last, void_volume, target, m_cri, tol, 300);
    EXPECT_EQ(passes, r.iterations) << "iterations = passes over the pairs";
    const auto at = thmc::hydrate_saturation(pairs, void_volume, r.lambda, m_cri);
    EXPECT_EQ(at.saturation, r.achieved_saturation);
    EXPECT_EQ(at.bonded_pairs, r.bonded_pairs);
    if (r.status == RadiusMultiplierStatus::converged) {
      ++converged;
      EXPECT_LE(std::fabs(at.saturation - target), tol);
    } else {
      ASSERT_EQ(r.status, RadiusMultiplierStatus::inside_jump) << k;
      ++jumps;
      // The bracket is closed to floating-point resolution around a change of the bonded set,
      // and S_MH steps over the target there.
      EXPECT_LE(r.lambda_above - r.lambda_below, 4 * std::numeric_limits<double>::epsilon() * r.lambda_above);
      const auto below = thmc::hydrate_saturation(pairs, void_volume, r.lambda_below, m_cri);
      const auto above = thmc::hydrate_saturation(pairs, void_volume, r.lambda_above, m_cri);
      EXPECT_EQ(below.saturation, r.saturation_below);
      EXPECT_EQ(above.saturation, r.saturation_above);
      EXPECT_LT(below.saturation, target - tol);
      EXPECT_GT(above.saturation, target + tol);
      EXPECT_LT(below.bonded_pairs, above.bonded_pairs);
      // The reported point is the closer side.
      EXPECT_DOUBLE_EQ(std::fabs(r.achieved_saturation - target),
                       std::fmin(target - below.saturation, above.saturation - target));
    }
  }
  EXPECT_GT(converged, 0);
  EXPECT_GT(jumps, 0);
}

TEST(Solver, TargetInsideAKnownJump) {
  // Pair A (g = 0) bonds at any lambda; pair B (g = 5 um, r = 0.1 mm) from lambda = g / (2 m_cri r) = 0.5.
  const double r = 1e-4, m_cri = 0.05, void_volume = 1e-12;
  const std::vector<Pair> pairs = {{r, r, 0.0}, {r, r, 5e-6}};
  const double va = thmc::hydrate_volume(r, r, 0.0, 0.5), vb = thmc::hydrate_volume(r, r, 5e-6, 0.5);
  const double target = (va + 0.5 * vb) / void_volume;
  const auto res = thmc::solve_radius_multiplier(pairs, void_volume, target, m_cri, 1e-12, 200);
  EXPECT_EQ(res.status, RadiusMultiplierStatus::inside_jump);
  EXPECT_NEAR(res.lambda_above, 0.5, 1e-15);
  EXPECT_LT(res.lambda_below, res.lambda_above);
  EXPECT_NEAR(res.saturation_below, va / void_volume, 1e-13 * va / void_volume);
  EXPECT_NEAR(res.saturation_above, (va + vb) / void_volume, 1e-13 * (va + vb) / void_volume);
  EXPECT_NEAR(std::fabs(res.achieved_saturation - target), 0.5 * vb / void_volume, 1e-12 * vb / void_volume);
  EXPECT_EQ(res.bonded_pairs, res.lambda == res.lambda_above ? 2u : 1u);
  EXPECT_LE(res.iterations, 200);
}

TEST(Solver, ContinuousPackingConvergesQuickly) {
  // m_cri = 0 and only contacts or overlaps: the bonded set never changes, S_MH(lambda) is continuous.
  const int n = 1000;
  const std::vector<Pair> pairs = synthetic_packing(n, -0.02, 0.0);
  const double void_volume = packing_void_volume(n);
  const double s_max = thmc::hydrate_saturation(pairs, void_volume, 1.0, 0.0).saturation;
  for (double f : {0.001, 0.1, 0.5, 0.99, 1.0}) {
    const auto res = thmc::solve_radius_multiplier(pairs, void_volume, f * s_max, 0.0, 1e-14, 100);
    EXPECT_EQ(res.status, RadiusMultiplierStatus::converged) << f;
    EXPECT_LE(std::fabs(thmc::hydrate_saturation(pairs, void_volume, res.lambda, 0.0).saturation - f * s_max), 1e-14);
    EXPECT_LT(res.iterations, 20) << f;
    EXPECT_EQ(res.bonded_pairs, pairs.size());
  }
  // A tolerance below the rounding of S_MH: the bracket closes without a jump, and says so.
  const auto fine = thmc::solve_radius_multiplier(pairs, void_volume, 0.3 * s_max, 0.0, 1e-300, 200);
  if (fine.status != RadiusMultiplierStatus::converged) {  // (an exact hit would be converged)
    EXPECT_EQ(fine.status, RadiusMultiplierStatus::resolution_limit);
    EXPECT_LE(fine.lambda_above - fine.lambda_below, 4 * std::numeric_limits<double>::epsilon());
    EXPECT_LT(std::fabs(fine.achieved_saturation - 0.3 * s_max), 1e-15 * s_max);
  }
  const auto top = thmc::solve_radius_multiplier(pairs, void_volume, s_max, 0.0, 1e-14, 100);
  EXPECT_EQ(top.lambda, 1.0);
  EXPECT_EQ(top.iterations, 1);
}

TEST(Solver, BudgetExhaustionIsReportedHonestly) {
  const int n = 500;
  const std::vector<Pair> pairs = synthetic_packing(n);
  const double void_volume = packing_void_volume(n);
  const double s_max = thmc::hydrate_saturation(pairs, void_volume, 1.0, 0.05).saturation;
  for (int budget : {1, 2, 4}) {
    int passes = 0;
    const CountingIterator first{pairs.data(), pairs.data(), &passes}, last{pairs.data() + n, pairs.data(), &passes};
    const auto res = thmc::unchecked::solve_radius_multiplier(first, last, void_volume, 0.37 * s_max, 0.05, 1e-15,
                                                              budget);
    EXPECT_EQ(res.status, RadiusMultiplierStatus::max_iterations) << budget;
    EXPECT_EQ(res.iterations, passes);
    EXPECT_LE(res.iterations, budget);
    EXPECT_EQ(thmc::hydrate_saturation(pairs, void_volume, res.lambda, 0.05).saturation, res.achieved_saturation);
  }
}

using thmc_test::expect_invalid;

TEST(Solver, TargetAboveTheMaximumThrowsNamingIt) {
  const int n = 400;
  const std::vector<Pair> pairs = synthetic_packing(n);
  const double void_volume = packing_void_volume(n);
  const double s_max = thmc::hydrate_saturation(pairs, void_volume, 1.0, 0.05).saturation;
  try {
    thmc::solve_radius_multiplier(pairs, void_volume, 1.01 * s_max, 0.05, 1e-12, 100);
    ADD_FAILURE() << "no exception";
  } catch (const thmc::invalid_argument& e) {
    EXPECT_EQ(e.parameter(), "target_saturation");
    EXPECT_DOUBLE_EQ(static_cast<double>(e.value()), 1.01 * s_max);
    const std::string msg = e.what();
    const std::string key = "maximum achievable S_MH = ";
    const auto at = msg.find(key);
    ASSERT_NE(at, std::string::npos) << msg;
    EXPECT_DOUBLE_EQ(std::stod(msg.substr(at + key.size())), s_max) << msg;
  }
  // The kernel reports the same as a status.
  const auto r = thmc::unchecked::solve_radius_multiplier(pairs.begin(), pairs.end(), void_volume, 1.01 * s_max, 0.05,
                                                          1e-12, 100);
  EXPECT_EQ(r.status, RadiusMultiplierStatus::unreachable);
  EXPECT_EQ(r.lambda, 1.0);
  EXPECT_EQ(r.achieved_saturation, s_max);
}

TEST(Solver, InvalidInputsThrowNamingTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Pair> good = {{1e-4, 1e-4, 0.0}, {1e-4, 2e-4, 1e-6}};
  expect_invalid([&] { thmc::solve_radius_multiplier(good, 1e-12, 0.0, 0.05, 1e-9, 50); }, "target_saturation");
  expect_invalid([&] { thmc::solve_radius_multiplier(good, 1e-12, -0.1, 0.05, 1e-9, 50); }, "target_saturation");
  expect_invalid([&] { thmc::solve_radius_multiplier(good, 1e-12, nan, 0.05, 1e-9, 50); }, "target_saturation");
  expect_invalid([&] { thmc::solve_radius_multiplier(good, 0.0, 0.1, 0.05, 1e-9, 50); }, "void_volume");
  expect_invalid([&] { thmc::solve_radius_multiplier(good, -1.0, 0.1, 0.05, 1e-9, 50); }, "void_volume");
  expect_invalid([&] { thmc::solve_radius_multiplier(good, 1e-12, 0.1, -0.05, 1e-9, 50); }, "m_cri");
  expect_invalid([&] { thmc::solve_radius_multiplier(good, 1e-12, 0.1, 0.05, 0.0, 50); }, "tolerance");
  expect_invalid([&] { thmc::solve_radius_multiplier(good, 1e-12, 0.1, 0.05, nan, 50); }, "tolerance");
  expect_invalid([&] { thmc::solve_radius_multiplier(good, 1e-12, 0.1, 0.05, 1e-9, 0); }, "max_iterations");
  expect_invalid([&] { thmc::hydrate_saturation(good, 1e-12, 0.0, 0.05); }, "lambda");
  expect_invalid([&] { thmc::hydrate_saturation(good, 1e-12, 1.5, 0.05); }, "lambda");
  expect_invalid([&] { thmc::hydrate_saturation(good, nan, 0.9, 0.05); }, "void_volume");
  expect_invalid([&] { thmc::hydrate_saturation(good, 1e-12, 0.9, nan); }, "m_cri");
  std::vector<Pair> bad = good;
  bad.push_back({1e-4, -1e-4, 0.0});
  expect_invalid([&] { thmc::hydrate_saturation(bad, 1e-12, 0.9, 0.05); }, "pairs[2].r2", "must be > 0");
  bad[2] = {1e-4, 1e-4, nan};
  expect_invalid([&] { thmc::solve_radius_multiplier(bad, 1e-12, 0.1, 0.05, 1e-9, 50); }, "pairs[2].gap");
  bad[2] = {1e-4, 1e-4, -3e-4};
  expect_invalid([&] { thmc::hydrate_saturation(bad, 1e-12, 0.9, 0.05); }, "pairs[2].gap", "centre distance");
  bad[2] = {0.0, 1e-4, 0.0};
  expect_invalid([&] { thmc::hydrate_saturation(bad, 1e-12, 0.9, 0.05); }, "pairs[2].r1");
}

TEST(Saturation, EvaluationAndSolveDoNotAllocate) {
  const int n = 300;
  const std::vector<Pair> pairs = synthetic_packing(n);
  const double void_volume = packing_void_volume(n);
  g_allocations = 0;
  g_count_allocations = true;
  const auto s = thmc::unchecked::hydrate_saturation(pairs.begin(), pairs.end(), void_volume, 0.7, 0.05);
  const auto r = thmc::unchecked::solve_radius_multiplier(pairs.begin(), pairs.end(), void_volume,
                                                          0.5 * s.saturation, 0.05, 1e-12, 200);
  g_count_allocations = false;
  EXPECT_EQ(g_allocations, 0);
  // The counter does see allocations.
  g_count_allocations = true;
  const std::vector<Pair> copy = pairs;
  g_count_allocations = false;
  EXPECT_GT(g_allocations, 0);
  EXPECT_EQ(copy.size(), pairs.size());
  EXPECT_NE(r.status, RadiusMultiplierStatus::unreachable);
  static_assert(noexcept(thmc::unchecked::hydrate_saturation(pairs.begin(), pairs.end(), 1.0, 0.7, 0.05)),
                "kernel must be noexcept");
}

TEST(Saturation, FloatAndLongDoubleInstantiate) {
  const std::vector<thmc::ParticlePair<float>> pf = {{1e-4f, 1e-4f, 0.0f}, {1e-4f, 2e-4f, 2e-6f}};
  const std::vector<thmc::ParticlePair<long double>> pl = {{1e-4L, 1e-4L, 0.0L}, {1e-4L, 2e-4L, 2e-6L}};
  const auto sf = thmc::hydrate_saturation(pf, 1e-12f, 0.9f, 0.05f);
  const auto sl = thmc::hydrate_saturation(pl, 1e-12L, 0.9L, 0.05L);
  EXPECT_EQ(sf.bonded_pairs, 2u);
  EXPECT_NEAR(sf.saturation, static_cast<float>(sl.saturation), 1e-5f * sf.saturation);
  const auto rf = thmc::solve_radius_multiplier(pf, 1e-12f, 0.5f * sf.saturation, 0.05f, 1e-6f, 100);
  const auto rl = thmc::solve_radius_multiplier(pl, 1e-12L, 0.5L * sl.saturation, 0.05L, 1e-15L, 100);
  EXPECT_NE(rf.status, RadiusMultiplierStatus::unreachable);
  EXPECT_NE(rl.status, RadiusMultiplierStatus::unreachable);
}

}  // namespace
