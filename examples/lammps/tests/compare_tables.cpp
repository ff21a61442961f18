// compare_tables A B RTOL [EXACT_COLUMNS [FIRST_STEP]]
// Compares two numeric tables written by fix ave/time (lines starting with '#' skipped; column 1
// = step). Every row of B must have a row of A with the same step; in it each column k must agree
// to RTOL relative to the largest |value| of column k in A (so columns that pass through zero are
// judged on their own scale). Columns in EXACT_COLUMNS (comma-separated, 1-based) must be equal.
// Rows of B before FIRST_STEP are not compared.
// Exit 0 when they agree; prints the largest difference per column either way.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {
std::map<long long, std::vector<double>> read_table(const char *path) {
  std::map<long long, std::vector<double>> rows;
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "compare_tables: cannot open %s\n", path);
    std::exit(2);
  }
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> v;
    double x;
    while (s >> x) v.push_back(x);
    if (!v.empty()) rows[static_cast<long long>(v[0])] = v;
  }
  return rows;
}
}  // namespace

int main(int argc, char **argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: compare_tables A B RTOL [EXACT_COLUMNS [FIRST_STEP]]\n");
    return 2;
  }
  const auto a = read_table(argv[1]);
  const auto b = read_table(argv[2]);
  const double rtol = std::atof(argv[3]);
  std::set<size_t> exact;
  if (argc > 4) {
    std::stringstream s(argv[4]);
    std::string item;
    while (std::getline(s, item, ',')) exact.insert(static_cast<size_t>(std::atoi(item.c_str())));
  }
  const long long first_step = argc > 5 ? std::atoll(argv[5]) : 0;
  if (a.empty() || b.empty()) {
    std::fprintf(stderr, "compare_tables: empty table\n");
    return 1;
  }
  const size_t ncol = a.begin()->second.size();
  std::vector<double> scale(ncol, 0.0), worst(ncol, 0.0);
  for (const auto &row : a)
    for (size_t k = 0; k < ncol && k < row.second.size(); ++k) scale[k] = std::fmax(scale[k], std::fabs(row.second[k]));
  bool ok = true;
  size_t matched = 0, reported = 0;
  for (const auto &row : b) {
    if (row.first < first_step) continue;
    const auto it = a.find(row.first);
    if (it == a.end()) {
      std::fprintf(stderr, "compare_tables: step %lld of %s missing in %s\n", row.first, argv[2], argv[1]);
      ok = false;
      continue;
    }
    if (row.second.size() != ncol || it->second.size() != ncol) {
      std::fprintf(stderr, "compare_tables: step %lld: column counts differ\n", row.first);
      ok = false;
      continue;
    }
    ++matched;
    for (size_t k = 0; k < ncol; ++k) {
      const double d = std::fabs(row.second[k] - it->second[k]);
      const double rel = scale[k] > 0 ? d / scale[k] : d;
      worst[k] = std::fmax(worst[k], rel);
      const bool bad = exact.count(k + 1) ? d != 0.0 : !(rel <= rtol);
      if (bad && ++reported <= 10) {
        std::fprintf(stderr, "compare_tables: step %lld column %zu: %.17g vs %.17g (relative %.3g)\n", row.first, k + 1,
                     it->second[k], row.second[k], rel);
      }
      if (bad) ok = false;
    }
  }
  if (reported > 10) std::fprintf(stderr, "compare_tables: ... %zu differences in all\n", reported);
  std::printf("compare_tables: %zu rows compared; largest relative difference per column:", matched);
  for (size_t k = 1; k < ncol; ++k) std::printf(" %.2g", worst[k]);
  std::printf("\n");
  return ok && matched > 0 ? 0 : 1;
}
