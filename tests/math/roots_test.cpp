#include <thmc/math/roots.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using thmc::math::RootStatus;

// f(x) = x^3 - 2x - 5 (Wallis' equation), root 2.0945514815423265914823865405793029638573...
constexpr double kWallis = 2.0945514815423265;
double wallis(double x) { return (x * x - 2) * x - 5; }

TEST(Roots, BisectionFindsWallisRootAndCountsEvaluations) {
  int calls = 0;
  auto f = [&](double x) { ++calls; return wallis(x); };
  const auto r = thmc::math::bisect(f, 2.0, 3.0, 1e-15, 200);
  EXPECT_EQ(r.status, RootStatus::converged);
  EXPECT_NEAR(r.root, kWallis, 4e-15);
  EXPECT_EQ(r.evaluations, calls);
  EXPECT_LE(r.lo, kWallis);
  EXPECT_GE(r.hi, kWallis);
}

TEST(Roots, BrentAndNewtonAgreeWithBisection) {
  int calls = 0;
  auto f = [&](double x) { ++calls; return wallis(x); };
  const auto b = thmc::math::brent(f, 2.0, 3.0, 1e-15, 100);
  EXPECT_EQ(b.status, RootStatus::converged);
  EXPECT_NEAR(b.root, kWallis, 4e-15);
  EXPECT_EQ(b.evaluations, calls);
  EXPECT_LT(b.evaluations, 15);

  calls = 0;
  auto fdf = [&](double x, double& fx, double& dfx) { ++calls; fx = wallis(x); dfx = 3 * x * x - 2; };
  const auto n = thmc::math::newton_bracketed(fdf, 2.0, 3.0, 2.5, 1e-15, 100);
  EXPECT_EQ(n.status, RootStatus::converged);
  EXPECT_NEAR(n.root, kWallis, 4e-15);
  EXPECT_EQ(n.evaluations, calls);
  EXPECT_LT(n.evaluations, 12);
}

TEST(Roots, NewtonFallsBackToBisectionOnFlatDerivative) {
  // atan has a tiny derivative far from 0: a raw Newton step from 10 overshoots to ~ -1.4e2.
  auto fdf = [](double x, double& fx, double& dfx) { fx = std::atan(x - 1); dfx = 1 / (1 + (x - 1) * (x - 1)); };
  const auto r = thmc::math::newton_bracketed(fdf, -20.0, 20.0, 15.0, 1e-14, 200);
  EXPECT_EQ(r.status, RootStatus::converged);
  EXPECT_NEAR(r.root, 1.0, 1e-13);
}

TEST(Roots, UnbracketedIntervalIsReportedNotThrown) {
  auto f = [](double x) { return x * x + 1; };
  EXPECT_EQ(thmc::math::bisect(f, -1.0, 1.0, 1e-12, 100).status, RootStatus::not_bracketed);
  EXPECT_EQ(thmc::math::brent(f, -1.0, 1.0, 1e-12, 100).status, RootStatus::not_bracketed);
}

TEST(Roots, BudgetExhaustionIsReported) {
  const auto r = thmc::math::bisect([](double x) { return wallis(x); }, 2.0, 3.0, 1e-15, 5);
  EXPECT_EQ(r.status, RootStatus::max_iterations);
  EXPECT_EQ(r.evaluations, 5);
  EXPECT_LE(r.lo, kWallis);
  EXPECT_GE(r.hi, kWallis);
}

}  // namespace
