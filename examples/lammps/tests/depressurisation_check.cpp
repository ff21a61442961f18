// depressurisation_check TABLE MARGIN_PA NORMALISATION
// Reads the table of inputs/in.depressurisation.lmp (CSV with a header: one row per increment at
// equilibrium) and checks it against the library's stability distance L(T, P, w) of each row
// (thmc::hydrate_properties with the reading NORMALISATION, published | exact | geometric, the one the
// deck gave pair thmc, other options the library's defaults, as pair thmc evaluates it; T and w from
// the table's columns). P_L0 is the largest P with L = 0 (bisection above P_eq, thmc::PaperCurve):
//   1. no bond has broken on any row whose pore pressure is at least P_L0 + MARGIN_PA;
//   2. bonds are still intact on the last row with L > 0 (so that check 3 tests something);
//   3. on every row with L = 0 no bond is intact, breakage = 1, and every bond intact on the last
//      row with L > 0 is counted as broken at L = 0 (breakage_stability);
//   4. stable_fraction is 1 where L > 0 and 0 where L = 0;
//   5. intact_bonds never rises and intact_bonds + broken_bonds is the same on every row.
// Prints what it read and exits 0 when every check holds, 1 otherwise (2: the table cannot be read).
#include <thmc/hydrate/equilibrium.hpp>
#include <thmc/hydrate/properties.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {
struct Table {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const char *name) const {
    const auto c = column.find(name);
    if (c == column.end()) {
      std::fprintf(stderr, "depressurisation_check: no column %s\n", name);
      std::exit(2);
    }
    return rows[row][c->second];
  }
};

std::vector<std::string> split(const std::string &line) {
  std::vector<std::string> out;
  std::istringstream s(line);
  std::string field;
  while (std::getline(s, field, ',')) out.push_back(field);
  return out;
}

Table read_table(const char *path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "depressurisation_check: cannot open %s\n", path);
    std::exit(2);
  }
  Table t;
  std::string line;
  if (!std::getline(in, line)) {
    std::fprintf(stderr, "depressurisation_check: %s is empty\n", path);
    std::exit(2);
  }
  const std::vector<std::string> names = split(line);
  for (std::size_t k = 0; k < names.size(); ++k) t.column[names[k]] = k;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> v;
    for (const std::string &f : split(line)) v.push_back(std::strtod(f.c_str(), nullptr));
    if (v.size() != names.size()) {
      std::fprintf(stderr, "depressurisation_check: a row of %zu fields, header of %zu\n", v.size(), names.size());
      std::exit(2);
    }
    t.rows.push_back(v);
  }
  return t;
}
}  // namespace

int main(int argc, char **argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: depressurisation_check TABLE MARGIN_PA published|exact|geometric\n");
    return 2;
  }
  thmc::HydrateOptions<double> options{};
  const std::string reading = argv[3];
  if (reading == "published") options.normalisation = thmc::Normalisation::published;
  else if (reading == "exact") options.normalisation = thmc::Normalisation::exact;
  else if (reading == "geometric") options.normalisation = thmc::Normalisation::geometric;
  else {
    std::fprintf(stderr, "depressurisation_check: normalisation %s: expected published, exact or geometric\n",
                 argv[3]);
    return 2;
  }
  const Table t = read_table(argv[1]);
  const double margin = std::strtod(argv[2], nullptr);
  if (t.rows.empty()) {
    std::fprintf(stderr, "depressurisation_check: no rows\n");
    return 2;
  }
  const double T = t.at(0, "temperature"), w = t.at(0, "salinity");
  const auto L = [&](double P) { return thmc::hydrate_properties(thmc::Environment<double>{T, P, w}, options).stability_distance; };
  const double p_eq = thmc::PaperCurve::pressure(T, w);
  double lo = p_eq, hi = t.at(0, "pore_pressure");
  if (!(L(hi) > 0.0)) {
    std::printf("FAILED: L = 0 on the first row (P %.6g Pa)\n", hi);
    return 1;
  }
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (L(mid) > 0.0 ? hi : lo) = mid;
  }
  const double p_l0 = lo;
  std::printf("P_eq(%g K, %g wt%%) = %.6g Pa, largest P with L = 0: %.6g Pa, margin %.6g Pa, %zu rows\n", T, w,
              p_eq, p_l0, margin, t.rows.size());

  int failures = 0;
  const auto fail = [&](const char *what, std::size_t r) {
    std::printf("FAILED: %s (row %zu: P %.6g Pa, intact %.0f, broken %.0f)\n", what, r + 1,
                t.at(r, "pore_pressure"), t.at(r, "intact_bonds"), t.at(r, "broken_bonds"));
    ++failures;
  };
  const double bonds = t.at(0, "intact_bonds") + t.at(0, "broken_bonds");
  std::size_t above_margin = 0, below = 0;
  long last_inside = -1;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double P = t.at(r, "pore_pressure");
    const double intact = t.at(r, "intact_bonds"), broken = t.at(r, "broken_bonds");
    const bool inside = L(P) > 0.0;
    std::printf("  P %10.6g Pa: L %.4g, intact %5.0f, broken %5.0f, breakage_stability %.6g\n", P, L(P), intact,
                broken, t.at(r, "breakage_stability"));
    if (t.at(r, "stable_fraction") != (inside ? 1.0 : 0.0)) fail("stable_fraction differs from L > 0", r);
    if (intact + broken != bonds) fail("intact + broken differs from the first row", r);
    if (r > 0 && intact > t.at(r - 1, "intact_bonds")) fail("intact bonds rose", r);
    if (P >= p_l0 + margin) {
      ++above_margin;
      if (broken != 0) fail("bonds broke above P_L0 + margin", r);
    }
    if (inside) {
      last_inside = static_cast<long>(r);
    } else {
      ++below;
      if (intact != 0) fail("bonds intact at L = 0", r);
      if (t.at(r, "breakage") != 1.0) fail("breakage below 1 at L = 0", r);
    }
  }
  if (above_margin == 0) {
    std::printf("FAILED: no row at P >= P_L0 + margin\n");
    ++failures;
  }
  if (below == 0 || last_inside < 0) {
    std::printf("FAILED: the path does not reach L = 0\n");
    ++failures;
  } else {
    const std::size_t r = static_cast<std::size_t>(last_inside);
    const double remaining = t.at(r, "intact_bonds");
    if (remaining == 0) fail("no bond left inside the field: the L = 0 check would test nothing", r);
    const double counted = t.at(t.rows.size() - 1, "breakage_stability") * bonds;
    std::printf("%.0f of %.0f bonds intact at P %.6g Pa; %.0f counted as broken at L = 0\n", remaining, bonds,
                t.at(r, "pore_pressure"), counted);
    if (std::fabs(counted - remaining) > 1e-6 * bonds) {
      std::printf("FAILED: breakage_stability differs from the bonds left at the last row with L > 0\n");
      ++failures;
    }
  }
  std::printf("depressurisation check: %s\n", failures == 0 ? "passed" : "failed");
  return failures == 0 ? 0 : 1;
}
