#include <thmc/math/roots.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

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

// ---- review additions: bracket order, bracket invariant, overflow, real types, budgets ----------

// Wallis' root to 40 digits (the same constant as kWallis), for float / long double checks.
constexpr long double kWallisLong = 2.0945514815423265914823865405793029638573L;

template <class Real>
Real ulps_from(Real x, long double exact) {
  const Real e = static_cast<Real>(exact);
  const Real ulp = std::nextafter(e, std::numeric_limits<Real>::infinity()) - e;
  return static_cast<Real>(std::fabs(static_cast<long double>(x) - exact) / ulp);
}

// The final bracket brackets: lo <= root <= hi and f(lo), f(hi) of opposite sign (or zero).
template <class Real>
void expect_valid_bracket(const std::function<Real(Real)>& f, const thmc::math::RootResult<Real>& r,
                          const char* what) {
  EXPECT_LE(r.lo, r.hi) << what;
  EXPECT_LE(r.lo, r.root) << what;
  EXPECT_LE(r.root, r.hi) << what;
  const Real flo = f(r.lo), fhi = f(r.hi);
  EXPECT_TRUE((flo <= 0 && fhi >= 0) || (flo >= 0 && fhi <= 0)) << what << ": f(lo) = " << flo << ", f(hi) = " << fhi;
}

TEST(Roots, ReversedBracketGivesTheSameRoot) {
  // A bracket given as (hi, lo) used to come back "converged" at its midpoint (bisect: 2.5,
  // newton: 2.25) because the width hi - lo < 0 passed the tolerance test at once.
  auto fdf = [](double x, double& fx, double& dfx) { fx = wallis(x); dfx = 3 * x * x - 2; };
  const auto b = thmc::math::bisect(wallis, 3.0, 2.0, 1e-15, 200);
  const auto n = thmc::math::newton_bracketed(fdf, 3.0, 2.0, 2.5, 1e-15, 200);
  const auto z = thmc::math::brent(wallis, 3.0, 2.0, 1e-15, 200);
  for (const auto& r : {b, n, z}) {
    EXPECT_EQ(r.status, RootStatus::converged);
    EXPECT_NEAR(r.root, kWallis, 4e-15);
    expect_valid_bracket<double>(wallis, r, "reversed");
  }
}

TEST(Roots, NewtonNeverReturnsARootOutsideItsBracket) {
  // (x-10)^3 - (x-10): roots 9, 10, 11, rising at the bracket ends. Started next to the middle root,
  // where f' < 0, a tiny Newton step used to be accepted as convergence: root 10 returned with the
  // bracket [8, 10 - 1e-14], which no longer contains it.
  auto f = [](double x) { const double y = x - 10; return y * y * y - y; };
  auto fdf = [&](double x, double& fx, double& dfx) { const double y = x - 10; fx = f(x); dfx = 3 * y * y - 1; };
  const auto r = thmc::math::newton_bracketed(fdf, 8.0, 12.0, 10 - 1e-14, 1e-14, 200);
  EXPECT_EQ(r.status, RootStatus::converged);
  expect_valid_bracket<double>(f, r, "middle root");
  // Every start: a true root, inside the returned bracket.
  for (double x0 = 8.01; x0 < 12; x0 += 0.037) {
    const auto q = thmc::math::newton_bracketed(fdf, 8.0, 12.0, x0, 1e-14, 200);
    EXPECT_EQ(q.status, RootStatus::converged) << x0;
    expect_valid_bracket<double>(f, q, "grid start");
    const double nearest = std::round(q.root);
    EXPECT_NEAR(q.root, nearest, 1e-12) << x0;
  }
}

TEST(Roots, BracketWiderThanTheLargestDoubleDoesNotOverflow) {
  // hi - lo = inf used to give bisect a root of +inf reported "converged" and brent a bracket
  // with lo = -inf.
  const double big = std::numeric_limits<double>::max();
  auto f = [](double x) { return x - 1; };
  auto fdf = [](double x, double& fx, double& dfx) { fx = x - 1; dfx = 1; };
  const auto b = thmc::math::bisect(f, -big, big, 1e-12, 3000);
  const auto z = thmc::math::brent(f, -big, big, 1e-12, 3000);
  const auto n = thmc::math::newton_bracketed(fdf, -big, big, 2 * big /* outside: start at the midpoint */, 1e-12, 3000);
  for (const auto& r : {b, z, n}) {
    EXPECT_EQ(r.status, RootStatus::converged);
    EXPECT_NEAR(r.root, 1.0, 2e-12);
    expect_valid_bracket<double>(f, r, "huge");
  }
}

TEST(Roots, FinalBracketIsValidAndCountsAreHonestOnAssortedFunctions) {
  struct Case {
    const char* name;
    std::function<double(double)> f, df;
    double lo, hi;
  };
  const std::vector<Case> cases = {
      {"wallis", wallis, [](double x) { return 3 * x * x - 2; }, 2.0, 3.0},
      {"exp", [](double x) { return std::exp(x) - 2; }, [](double x) { return std::exp(x); }, -5.0, 5.0},
      {"atan", [](double x) { return std::atan(x - 1); }, [](double x) { return 1 / (1 + (x - 1) * (x - 1)); }, -20.0, 20.0},
      {"steep", [](double x) { return std::tanh(1e3 * (x - 0.3)); },
       [](double x) { const double t = std::tanh(1e3 * (x - 0.3)); return 1e3 * (1 - t * t); }, 0.0, 1.0},
      {"step", [](double x) { return x < 1.5 ? -1.0 : 1.0; }, [](double) { return 0.0; }, 1.0, 2.0},
      {"cubic3", [](double x) { const double y = x - 10; return y * y * y - y; },
       [](double x) { const double y = x - 10; return 3 * y * y - 1; }, 8.0, 12.5},
      {"flat", [](double x) { return std::pow(x - 0.7, 5); }, [](double x) { return 5 * std::pow(x - 0.7, 4); }, 0.0, 1.0},
  };
  for (const auto& c : cases) {
    for (int budget : {3, 7, 200}) {
      for (double tol : {0.0, 1e-15, 1e-8}) {
        int calls = 0;
        auto f = [&](double x) { ++calls; return c.f(x); };
        auto fdf = [&](double x, double& fx, double& dfx) { ++calls; fx = c.f(x); dfx = c.df(x); };
        const auto b = thmc::math::bisect(f, c.lo, c.hi, tol, budget);
        EXPECT_EQ(b.evaluations, calls) << c.name;
        EXPECT_LE(b.evaluations, budget) << c.name;
        calls = 0;
        const auto z = thmc::math::brent(f, c.lo, c.hi, tol, budget);
        EXPECT_EQ(z.evaluations, calls) << c.name;
        EXPECT_LE(z.evaluations, budget) << c.name;
        calls = 0;
        const auto n = thmc::math::newton_bracketed(fdf, c.lo, c.hi, c.lo + 0.3 * (c.hi - c.lo), tol, budget);
        EXPECT_EQ(n.evaluations, calls) << c.name;
        EXPECT_LE(n.evaluations, budget) << c.name;
        for (const auto& r : {b, z, n}) {
          expect_valid_bracket<double>(c.f, r, c.name);
          EXPECT_NE(r.status, RootStatus::not_bracketed) << c.name;
          if (budget == 200) {
            EXPECT_EQ(r.status, RootStatus::converged) << c.name << " tol " << tol;
          }
        }
        // Bisection and Brent stop on the bracket width; Newton on its step, so its bracket may stay
        // wide: check its root against Brent's at full precision instead.
        for (const auto& r : {b, z}) {
          if (r.status == RootStatus::converged && tol > 0 && c.f(r.root) != 0) {  // f == 0: exact stop
            EXPECT_LE(r.hi - r.lo, 2 * tol * std::fmax(std::fabs(r.lo), std::fabs(r.hi)) + 1e-300) << c.name;
          }
        }
        if (n.status == RootStatus::converged && tol > 0) {
          const auto ref = thmc::math::brent(c.f, n.lo, n.hi, 0.0, 400);
          // Step-based stop: at a root of multiplicity m the error is (m - 1) steps (m = 5 for "flat").
          EXPECT_NEAR(n.root, ref.root, 8 * tol * std::fabs(ref.root) + 1e-300) << c.name << " tol " << tol;
        }
      }
    }
  }
}

TEST(Roots, BudgetExhaustionIsReportedByNewtonAndBrent) {
  int calls = 0;
  auto f = [&](double x) { ++calls; return wallis(x); };
  auto fdf = [&](double x, double& fx, double& dfx) { ++calls; fx = wallis(x); dfx = 3 * x * x - 2; };
  const auto z = thmc::math::brent(f, 2.0, 3.0, 0.0, 4);
  EXPECT_EQ(z.status, RootStatus::max_iterations);
  EXPECT_EQ(z.evaluations, 4);
  EXPECT_EQ(calls, 4);
  calls = 0;
  const auto n = thmc::math::newton_bracketed(fdf, 2.0, 3.0, 2.9, 0.0, 4);
  EXPECT_EQ(n.status, RootStatus::max_iterations);
  EXPECT_EQ(n.evaluations, 4);
  EXPECT_EQ(calls, 4);
  for (const auto& r : {z, n}) expect_valid_bracket<double>(wallis, r, "budget");
  // A budget below the two end-point evaluations still costs (and reports) two.
  calls = 0;
  const auto b = thmc::math::bisect(f, 2.0, 3.0, 1e-12, 0);
  EXPECT_EQ(b.status, RootStatus::max_iterations);
  EXPECT_EQ(b.evaluations, 2);
  EXPECT_EQ(calls, 2);
}

TEST(Roots, RootAtZeroRelativeToleranceOnly) {
  // The tolerance is relative: bisection toward a root at exactly 0 can only stop by hitting f = 0
  // (never, from [-1, 2]), so it must report the budget honestly with a bracket that holds 0.
  // Brent and Newton reach f == 0 exactly (sin(x) == x for tiny x).
  auto f = [](double x) { return std::sin(x); };
  auto fdf = [](double x, double& fx, double& dfx) { fx = std::sin(x); dfx = std::cos(x); };
  const auto b = thmc::math::bisect(f, -1.0, 2.0, 1e-12, 200);
  EXPECT_EQ(b.status, RootStatus::max_iterations);
  EXPECT_EQ(b.evaluations, 200);
  expect_valid_bracket<double>(f, b, "bisect at 0");
  EXPECT_LE(std::fabs(b.root), 1e-50);
  const auto z = thmc::math::brent(f, -1.0, 2.0, 1e-12, 200);
  const auto n = thmc::math::newton_bracketed(fdf, -1.0, 2.0, 0.5, 1e-12, 200);
  for (const auto& r : {z, n}) {
    EXPECT_EQ(r.status, RootStatus::converged);
    EXPECT_LE(std::fabs(r.root), 1e-12);
    expect_valid_bracket<double>(f, r, "at 0");
  }
}

template <class Real>
void check_real_type() {
  auto f = [](Real x) { return (x * x - Real(2)) * x - Real(5); };
  auto fdf = [&](Real x, Real& fx, Real& dfx) { fx = f(x); dfx = Real(3) * x * x - Real(2); };
  // Full precision (rel_tol = 0): within a few ulps of the 40-digit root, all three terminate.
  const auto b = thmc::math::bisect(f, Real(2), Real(3), Real(0), 400);
  const auto n = thmc::math::newton_bracketed(fdf, Real(2), Real(3), Real(2.5), Real(0), 400);
  const auto z = thmc::math::brent(f, Real(2), Real(3), Real(0), 400);
  for (const auto& r : {b, n, z}) {
    EXPECT_EQ(r.status, RootStatus::converged);
    EXPECT_LE(ulps_from(r.root, kWallisLong), Real(4));
    EXPECT_LE(r.lo, r.root);
    EXPECT_LE(r.root, r.hi);
  }
  EXPECT_LE(b.evaluations, std::numeric_limits<Real>::digits + 3);
  EXPECT_LT(z.evaluations, 16);
  EXPECT_LT(n.evaluations, 16);
  // A loose tolerance is honoured, not exceeded by much.
  const Real tol = Real(1e-5);
  for (const auto& r : {thmc::math::bisect(f, Real(2), Real(3), tol, 400),
                        thmc::math::newton_bracketed(fdf, Real(2), Real(3), Real(2.5), tol, 400),
                        thmc::math::brent(f, Real(2), Real(3), tol, 400)}) {
    EXPECT_EQ(r.status, RootStatus::converged);
    EXPECT_LE(std::fabs(static_cast<long double>(r.root) - kWallisLong), 2 * tol * kWallisLong);
  }
}

TEST(Roots, FloatDoubleLongDouble) {
  check_real_type<float>();
  check_real_type<double>();
  check_real_type<long double>();
}

}  // namespace
