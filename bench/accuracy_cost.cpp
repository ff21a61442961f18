// Error against run time for every numerical choice in thmc, each measured against a
// high-precision reference. Prints the tables and writes them as CSV.
//
//   thmc_accuracy_cost [--csv PATH]   (default: accuracy_cost.csv in the working directory)
//
// Google Benchmark flags (--benchmark_*) are ignored with a note; any other argument is an error.
//
// Times are medians of repeated timed batches (std::chrono::steady_clock) on this machine;
// errors are maxima of |approx - reference| / |reference| over the grid named in each table.
#include <thmc/bond.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "support/quadrature.hpp"
#include "synthetic_packing.hpp"

namespace {

volatile double g_sink = 0;  // keeps timed results alive

// Median over `repeats` batches of ns per call of f(i) for i in [0, n).
double ns_per_call(std::size_t n, const std::function<double(std::size_t)>& f, int repeats = 7) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    double acc = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) acc += f(i);
    const auto t1 = std::chrono::steady_clock::now();
    g_sink = g_sink + acc;
    t.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(n));
  }
  std::nth_element(t.begin(), t.begin() + repeats / 2, t.end());
  return t[static_cast<std::size_t>(repeats / 2)];
}

struct Row {
  std::string quantity, method, setting;
  double max_rel_error, mean_iterations, ns;
};

std::vector<Row> rows;

void print_header(const char* title, const char* reference) {
  std::printf("\n## %s\nreference: %s\n", title, reference);
  std::printf("%-34s %-14s %14s %10s %12s\n", "method", "setting", "max rel error", "iter", "ns/call");
}
void add(const Row& r) {
  rows.push_back(r);
  std::printf("%-34s %-14s %14.3e %10.3g %12.1f\n", r.method.c_str(), r.setting.c_str(), r.max_rel_error,
              r.mean_iterations, r.ns);
}
double rel(long double approx, long double ref) {
  return static_cast<double>(std::fabs(approx - ref) / std::fmax(std::fabs(ref), 1e-300L));
}

// ---------------------------------------------------------------------------------------------
struct StatePoint { double T, P, w; };
std::vector<StatePoint> stability_grid() {
  std::vector<StatePoint> g;
  for (double T = 262; T <= 300; T += 2)
    for (double lp = 0; lp <= 1; lp += 0.1)
      for (double w : {0.0, 3.0, 6.0, 10.0}) {
        const double peq = thmc::equilibrium_pressure(T, w);
        const double P = peq * std::pow(30e6 / peq, lp) * 1.001;
        if (P > peq * 1.0005 && P < 60e6) g.push_back({T, P, w});
      }
  return g;
}

void stability_table() {
  using thmc::Normalisation;
  const auto grid = stability_grid();
  print_header("Stability distance L (eqs. 21/22), T 262-300 K, P_eq < P <= 30 MPa, w 0-10 wt%",
               "eq. 21 with the unrounded divisor sqrt(3.5^2 + 1), in long double; error column = max ABSOLUTE error in L "
               "(L is O(0.01-1); near the equilibrium line L -> 0 and eq. 22's rounded coefficients shift the line itself)");
  for (const Normalisation n : {Normalisation::published, Normalisation::exact}) {
    double err = 0;
    for (const auto& p : grid) {
      const long double ref = thmc::unchecked::stability_distance<long double>(p.T, p.P, p.w, Normalisation::exact);
      err = std::max(err, static_cast<double>(std::fabs(thmc::unchecked::stability_distance(p.T, p.P, p.w, n) - ref)));
    }
    const double ns = ns_per_call(grid.size() * 50, [&](std::size_t i) {
      const auto& p = grid[i % grid.size()];
      return thmc::unchecked::stability_distance(p.T, p.P, p.w, n);
    });
    add({"L", n == Normalisation::published ? "eq. 22 printed coefficients" : "eq. 21 exact (double)", "-", err, 0, ns});
  }
}

// ---------------------------------------------------------------------------------------------
void tensile_table() {
  using thmc::Normalisation;
  using thmc::TensileSolver;
  const auto grid = stability_grid();
  const double alpha = 30;
  print_header("Tensile strength sigma_t (eq. 23), same grid, alpha_s = 30, published L",
               "bisection of eq. 23 in long double to 1 ulp; error relative to max(sigma_t, 1e-3 P)");
  std::vector<long double> ref(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const auto& p = grid[i];
    ref[i] = thmc::unchecked::solve_tensile_strength<long double>(p.T, p.P, p.w, alpha, Normalisation::published,
                                                                  TensileSolver::bisection).tensile_strength;
  }
  auto report = [&](const char* method, const char* setting, auto&& solve) {
    double err = 0, iters = 0;
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const auto s = solve(grid[i]);
      const long double scale = std::max(std::fabs(ref[i]), 1e-3L * grid[i].P);  // sigma_t = P - s cancels near 0
      err = std::max(err, static_cast<double>(std::fabs(s.first - ref[i]) / scale));
      iters += s.second;
    }
    const double ns = ns_per_call(grid.size() * 5, [&](std::size_t i) { return solve(grid[i % grid.size()]).first; });
    add({"sigma_t", method, setting, err, iters / static_cast<double>(grid.size()), ns});
  };
  report("closed form (Wright omega)", "machine", [&](const StatePoint& p) {
    const auto s = thmc::unchecked::solve_tensile_strength(p.T, p.P, p.w, alpha, Normalisation::published,
                                                           TensileSolver::closed_form);
    return std::make_pair(s.tensile_strength, static_cast<double>(s.iterations));
  });
  for (const double tol : {1e-4, 1e-8, 1e-12, 4.4e-16}) {
    char setting[32];
    std::snprintf(setting, sizeof setting, "rtol %.0e", tol);
    auto residual = [&](const StatePoint& p) {
      return [&p, alpha](double s) {
        double d;
        return thmc::unchecked::tensile_residual(p.T, p.P, p.w, alpha, Normalisation::published, s, d);
      };
    };
    auto lo = [](const StatePoint& p) { return thmc::unchecked::equilibrium_pressure(p.T, p.w) * (1 - 1e-15); };
    report("bisection", setting, [&](const StatePoint& p) {
      const auto r = thmc::math::bisect(residual(p), lo(p), p.P, tol, 400);
      return std::make_pair(p.P - r.root, static_cast<double>(r.evaluations));
    });
    report("Brent", setting, [&](const StatePoint& p) {
      const auto r = thmc::math::brent(residual(p), lo(p), p.P, tol, 400);
      return std::make_pair(p.P - r.root, static_cast<double>(r.evaluations));
    });
    report("safeguarded Newton", setting, [&](const StatePoint& p) {
      auto fdf = [&p, alpha](double s, double& f, double& df) {
        f = thmc::unchecked::tensile_residual(p.T, p.P, p.w, alpha, Normalisation::published, s, df);
      };
      const auto r = thmc::math::newton_bracketed(fdf, lo(p), p.P, p.P, tol, 400);
      return std::make_pair(p.P - r.root, static_cast<double>(r.evaluations));
    });
  }
}

// ---------------------------------------------------------------------------------------------
// Reference K_nb / E and K_rb / E by tanh-sinh in long double on geometric panels in t = rho^2.
std::array<long double, 2> stiffness_reference(long double r1, long double r2, long double gap, long double rb,
                                               long double rel_tol = 2e-18L) {
  auto h = [&](long double t) {
    return gap + t / (r1 + std::sqrt((r1 - std::sqrt(t)) * (r1 + std::sqrt(t)))) +
           t / (r2 + std::sqrt((r2 - std::sqrt(t)) * (r2 + std::sqrt(t))));
  };
  auto f = [&](long double t) { const long double hv = h(t); return std::array<long double, 2>{1 / hv, t / hv}; };
  const long double pi = 3.141592653589793238462643383279502884L, T = rb * rb;
  long double hi = T, lo = std::max(T * 1e-30L, gap * std::min(r1, r2) * 1e-3L);
  std::array<long double, 2> sum{};
  auto panel = [&](long double a, long double b) {
    const auto p = thmc_test::tanh_sinh<2>(f, a, b, rel_tol);
    sum[0] += p.value[0];
    sum[1] += p.value[1];
  };
  while (hi > lo * 4) { panel(hi / 4, hi); hi /= 4; }
  panel(0, hi);
  return {pi * sum[0], pi / 2 * sum[1]};
}

void stiffness_table() {
  struct Case { double r1, r2, gap, lambda; };
  std::vector<Case> grid;
  for (double ratio : {1.0, 2.0, 5.0})
    for (double lambda : {1.0, 0.9, 0.5, 0.1, 0.01})
      for (double m : {100.0, 1.0, 0.05, 1e-3, 1e-6, 1e-8})
        grid.push_back({1e-4, 1e-4 * ratio, m * 2 * lambda * 1e-4, lambda});
  std::vector<std::array<long double, 2>> ref;
  for (const auto& c : grid) ref.push_back(stiffness_reference(c.r1, c.r2, c.gap, c.lambda * c.r1));
  print_header("Bond stiffness K_nb, K_rb (Table 2), r2/r1 in {1,2,5}, lambda 1..0.01 (n 1..100), m 100..1e-8",
               "tanh-sinh quadrature of the defining integrals in long double, geometric panels");
  const double E = 1.0, floor = 1e-12;
  auto report = [&](const char* method, const char* setting, bool equal_only, auto&& eval) {
    double err = 0;
    std::size_t used = 0;
    for (std::size_t i = 0; i < grid.size(); ++i) {
      if (equal_only && grid[i].r1 != grid[i].r2) continue;
      const auto k = eval(grid[i]);
      err = std::max({err, rel(k[0], ref[i][0]), rel(k[1], ref[i][1])});
      ++used;
    }
    const double ns = ns_per_call(used * 20, [&](std::size_t i) {
      std::size_t j = i % grid.size();
      if (equal_only) j = j % 30;  // the equal-radius block comes first
      return eval(grid[j])[0];
    });
    add({"stiffness", method, setting, err, 0, ns});
  };
  report("stable closed form (bond_stiffness)", "exact", false, [&](const Case& c) {
    const auto k = thmc::unchecked::bond_stiffness(E, 0.3, c.r1, c.r2, c.gap, c.lambda, floor);
    return std::array<double, 2>{k.normal, k.rolling};
  });
  report("paper's printed form (equal r)", "exact", true, [&](const Case& c) {
    const double w = 2 * c.lambda * c.r1, n = 1 / c.lambda, m = c.gap / w;
    return std::array<double, 2>{E * w * thmc::unchecked::normal_stiffness_factor_paper_form(n, m),
                                 E * w * w * w * thmc::unchecked::rolling_stiffness_factor_paper_form(n, m)};
  });
  auto gl = [&](auto rule, const char* setting) {
    report("Gauss-Legendre in log(h)", setting, false, [&](const Case& c) {
      const auto k = thmc::unchecked::bond_stiffness_gauss_legendre(rule, E, 0.3, c.r1, c.r2, c.gap, c.lambda, floor);
      return std::array<double, 2>{k.normal, k.rolling};
    });
  };
  gl(thmc::unchecked::make_gauss_legendre_rule<double, 4>(), "k = 4");
  gl(thmc::unchecked::make_gauss_legendre_rule<double, 8>(), "k = 8");
  gl(thmc::unchecked::make_gauss_legendre_rule<double, 16>(), "k = 16");
  gl(thmc::unchecked::make_gauss_legendre_rule<double, 32>(), "k = 32");
  for (const long double tol : {1e-6L, 1e-10L}) {
    report("adaptive tanh-sinh (long double)", tol > 1e-8L ? "rtol 1e-6" : "rtol 1e-10", false, [&](const Case& c) {
      const auto k = stiffness_reference(c.r1, c.r2, c.gap, c.lambda * c.r1, tol);
      return std::array<double, 2>{static_cast<double>(k[0]), static_cast<double>(k[1])};
    });
  }
}

// ---------------------------------------------------------------------------------------------
void radius_multiplier_table() {
  const thmc_bench::SyntheticPacking packing = thmc_bench::synthetic_packing(20000, 99);
  const auto& pairs = packing.pairs;
  const double void_volume = packing.void_volume;
  const double target = 0.5 * thmc::unchecked::hydrate_saturation(pairs.begin(), pairs.end(), void_volume, 1.0, 0.05).saturation;
  print_header("Radius multiplier lambda from S_MH (eq. 14), 20000 pairs, target S_MH = S_MH(1)/2",
               "the solver's own re-evaluation of S_MH at the returned lambda; error = |S - target| / target");
  for (const double tol : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10}) {
    thmc::RadiusMultiplierResult<double> res{};
    const double ns = ns_per_call(1, [&](std::size_t) {
      res = thmc::unchecked::solve_radius_multiplier(pairs.begin(), pairs.end(), void_volume, target * 1.0, 0.05,
                                                     tol * target, 200);
      return res.lambda;
    }, 5);
    char setting[32];
    std::snprintf(setting, sizeof setting, "tol %.0e", tol);
    add({"lambda", "Brent on S_MH(lambda)", setting, std::fabs(res.achieved_saturation - target) / target,
         static_cast<double>(res.iterations), ns});
  }
}

// ---------------------------------------------------------------------------------------------
void integration_table() {
  // A bonded pair in its normal mode, integrated by velocity Verlet (kick-drift-kick).
  using Model = thmc::ContactModel<double, thmc::feature::full>;
  const double r = 1e-4, density = 2650, kn = 2e5, gap = 1e-6;
  const double mass = density * 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
  const double mu = mass / 2, omega = std::sqrt(kn / mu), period = 2 * 3.14159265358979323846 / omega;
  print_header("Time integration of a bonded pair (velocity Verlet), normal mode, 200 periods",
               "analytic w = sqrt(K_nb / mu); error column = relative frequency error; iter = max relative energy deviation");
  const thmc::ContactParameters<double> params{};
  thmc::BondProperties<double> bond{kn, 1e-4, 1e12, 1e12, 9e-5};
  const double dt_crit = 2 / omega;
  for (const double f : {0.02, 0.05, 0.1, 0.2, 0.5, 0.8, 0.95}) {
    const double dt = f * dt_crit;
    thmc::PairKinematics<double> k{{0, 0, 0}, {2 * r + gap, 0, 0}, {}, {1e-4, 0, 0}, {}, {}, r, r};
    Model::State s = Model::create_bond(Model::State{}, bond);
    auto out = Model::step(params, s, k, 0.0, 0);  // initial forces: no increment
    s = out.state;
    const double e0 = 0.5 * mass * 1e-8;
    double prev = 0, first = -1, last = -1, drift = 0;
    int crossings = 0;
    const long steps = static_cast<long>(200 * period / dt);
    const auto t0 = std::chrono::steady_clock::now();
    for (long n = 1; n <= steps; ++n) {
      k.velocity_i += out.forces.force_i * (dt / 2 / mass);
      k.velocity_j -= out.forces.force_i * (dt / 2 / mass);
      k.position_i += k.velocity_i * dt;
      k.position_j += k.velocity_j * dt;
      out = Model::step(params, s, k, dt, n);
      s = out.state;
      k.velocity_i += out.forces.force_i * (dt / 2 / mass);
      k.velocity_j -= out.forces.force_i * (dt / 2 / mass);
      const double ext = k.position_j.x - k.position_i.x - 2 * r - gap;
      const double energy = 0.5 * mass * (thmc::dot(k.velocity_i, k.velocity_i) + thmc::dot(k.velocity_j, k.velocity_j)) +
                            0.5 * kn * ext * ext;
      drift = std::max(drift, std::fabs(energy - e0) / e0);
      if (prev < 0 && ext >= 0) {
        const double t = (static_cast<double>(n) - ext / (ext - prev)) * dt;
        if (first < 0) first = t; else last = t;
        ++crossings;
      }
      prev = ext;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double measured = 2 * 3.14159265358979323846 * (crossings - 1) / (last - first);
    char setting[32];
    std::snprintf(setting, sizeof setting, "dt/dt_c %.2f", f);
    add({"integration", "velocity Verlet", setting, std::fabs(measured - omega) / omega, drift,
         seconds * 1e9 / 200});  // ns per simulated period
  }
  std::printf("(integration rows: 'iter' = max relative energy deviation, 'ns/call' = ns per simulated period)\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = "accuracy_cost.csv";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--csv" && i + 1 < argc) {
      out = argv[++i];
    } else if (arg.rfind("--csv=", 0) == 0 && arg.size() > 6) {
      out = arg.substr(6);
    } else if (arg.rfind("--benchmark_", 0) == 0) {
      std::fprintf(stderr, "%s: ignoring '%s' (not a Google Benchmark program)\n", argv[0], argv[i]);
    } else {
      const bool help = arg == "-h" || arg == "--help";
      if (!help) std::fprintf(stderr, "%s: unknown or incomplete argument '%s'\n", argv[0], argv[i]);
      std::fprintf(help ? stdout : stderr, "usage: %s [--csv PATH]   (default: accuracy_cost.csv)\n", argv[0]);
      return help ? 0 : 2;
    }
  }
  std::ofstream csv(out);  // opened first: a bad path fails before the tables run
  if (!csv) {
    std::fprintf(stderr, "%s: cannot write '%s'\n", argv[0], out.c_str());
    return 1;
  }
  std::printf("# thmc: accuracy against cost of each numerical choice\n");
  stability_table();
  tensile_table();
  stiffness_table();
  radius_multiplier_table();
  integration_table();
  csv << "quantity,method,setting,max_rel_error,mean_iterations,ns_per_call\n";
  for (const auto& r : rows)
    csv << r.quantity << ",\"" << r.method << "\"," << r.setting << ',' << r.max_rel_error << ','
        << r.mean_iterations << ',' << r.ns << '\n';
  std::printf("\nwrote %s\n", out.c_str());
  return 0;
}
