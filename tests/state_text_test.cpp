// thmc/state_text.hpp: contact states as versioned, self-describing text; read back to the bit,
// columns matched by name, every bad file refused naming its line.
#include <thmc/thmc.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/expect_invalid.hpp"
#include "support/pair_motion.hpp"

namespace {

template <class State>
std::string bytes_of_fields(const State& s) {  // the described bytes (no padding)
  std::string b;
  thmc::for_each_field(s, [&](const thmc::FieldInfo&, const auto& v) {
    b.append(reinterpret_cast<const char*>(&v), sizeof v);
  });
  return b;
}

/// States met along a random bonded and particle motion (intact, broken, touching, apart).
template <class Model>
std::vector<thmc::ContactRecord<typename Model::State>> sample_states(unsigned seed) {
  using Real = typename Model::real_type;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<thmc::ContactRecord<typename Model::State>> out;
  const typename Model::Parameters params{};
  for (int pair = 0; pair < 12; ++pair) {
    thmc::PairKinematics<Real> k{};
    k.radius_i = Real(1e-4);
    k.radius_j = Real(1e-4 * (1 + 0.5 * u(rng)));
    k.position_j = {Real(k.radius_i + k.radius_j - 1e-6 + 2e-6 * u(rng)), Real(1e-6 * u(rng)), Real(0)};
    typename Model::State s{};
    if constexpr (Model::has_bond) {
      const auto b = thmc_test::test_bond();
      const thmc::BondProperties<Real> p{Real(b.normal_stiffness), Real(b.rolling_stiffness),
                                          Real(b.tensile_resistance), Real(b.compressive_resistance),
                                          Real(b.bond_radius)};
      if (pair % 3 != 0) {
        if constexpr (Model::has_environment_updates)
          s = Model::create_bond(s, p, Real(1e8));
        else
          s = Model::create_bond(s, p);
      }
    }
    const Real speed = Real(0.1 * pair);
    for (int n = 0; n < 60; ++n) {
      k.velocity_j = {Real(speed * (1 + u(rng))), Real(speed * u(rng)), Real(speed * u(rng))};
      k.angular_velocity_j = {Real(300 * u(rng)), Real(300 * u(rng)), Real(300 * u(rng))};
      s = Model::step(params, s, k, Real(1e-8), n).state;
      k.position_j = k.position_j + k.velocity_j * Real(1e-8);
    }
    out.push_back({pair, 1000 + pair, s});
  }
  return out;
}

template <class Model>
void round_trip(const char* composition) {
  const auto records = sample_states<Model>(7);
  std::ostringstream out;
  thmc::write_states(out, records, composition);
  std::istringstream in(out.str());
  const auto back = thmc::read_states<typename Model::State>(in, "s.txt", composition);
  ASSERT_EQ(back.size(), records.size());
  for (std::size_t k = 0; k < back.size(); ++k) {
    EXPECT_EQ(back[k].id_i, records[k].id_i);
    EXPECT_EQ(back[k].id_j, records[k].id_j);
    EXPECT_EQ(bytes_of_fields(back[k].state), bytes_of_fields(records[k].state)) << composition << " contact " << k;
  }
}

using All = thmc::ContactModel<double, thmc::feature::all>;

std::string written_all() {
  std::ostringstream out;
  thmc::write_states(out, sample_states<All>(3), "all");
  return out.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

void expect_refused(const std::string& text, const std::string& where, const std::string& why) {
  std::istringstream in(text);
  thmc_test::expect_invalid([&] { thmc::read_states<All::State>(in, "s.txt", "all"); }, where, why);
}

}  // namespace

TEST(StateText, EveryCompositionReadsBackToTheBit) {
  round_trip<thmc::ContactModel<double, thmc::feature::all>>("all");
  round_trip<thmc::ContactModel<double, thmc::feature::full>>("full");
  round_trip<thmc::ContactModel<double, thmc::feature::particle_only>>("particle_only");
  round_trip<thmc::ContactModel<double, thmc::feature::full, thmc::HertzMindlinParticle>>("hertz_mindlin");
  round_trip<thmc::ContactModel<float, thmc::feature::all>>("all");
}

TEST(StateText, ColumnsAreMatchedByNameInAnyOrder) {
  // Reverse the order of the state's columns (and of every row's values): the same states.
  const auto lines = lines_of(written_all());
  std::vector<std::string> reversed = lines;
  for (std::size_t k = 5; k < lines.size(); ++k) {
    auto w = std::vector<std::string>();
    std::istringstream in(lines[k]);
    for (std::string x; in >> x;) w.push_back(x);
    const std::size_t first = k == 5 ? 3 : 2;  // "columns id_i id_j" / "id_i id_j"
    std::reverse(w.begin() + std::ptrdiff_t(first), w.end());
    std::string l;
    for (const auto& x : w) l += (l.empty() ? "" : " ") + x;
    reversed[k] = l;
  }
  std::istringstream a(joined(lines)), b(joined(reversed));
  const auto x = thmc::read_states<All::State>(a, "a", "all");
  const auto y = thmc::read_states<All::State>(b, "b", "all");
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t k = 0; k < x.size(); ++k) EXPECT_EQ(bytes_of_fields(x[k].state), bytes_of_fields(y[k].state));
}

TEST(StateText, BadFilesAreRefusedNamingTheLine) {
  const auto lines = lines_of(written_all());
  ASSERT_EQ(lines[0], "# thmc contact states");
  ASSERT_EQ(lines[5].rfind("columns id_i id_j normal.x normal.y normal.z gap:m", 0), 0u) << lines[5];
  auto edit = [&](std::size_t n, const std::string& l) {
    auto e = lines;
    e[n] = l;
    return joined(e);
  };
  expect_refused("x = 1\n", "s.txt:1", "not a thmc contact-state file");
  expect_refused(edit(1, "format 2"), "s.txt:2", "format 2: this build reads formats 1 to 1");
  expect_refused(edit(3, "composition full"), "s.txt:4", "states of the composition 'full'; this law is 'all'");
  std::string cols = lines[5];
  expect_refused(edit(5, cols.replace(cols.find(" gap:m"), 6, " gap:mm")), "s.txt:6",
                 "column 'gap:mm' is not a field of this build's state");
  cols = lines[5];
  expect_refused(edit(5, cols.substr(0, cols.rfind(' '))), "s.txt:6", "no column 'bond_youngs_modulus:Pa'");
  // A value that does not read, a state the library refuses (a normal that is not a unit vector).
  std::string row = lines[7];
  const std::size_t third = row.find(' ', row.find(' ') + 1);  // id_i id_j | normal.x ...
  expect_refused(edit(7, row.substr(0, third) + " 0.6x" + row.substr(row.find(' ', third + 1))), "s.txt:8",
                 "column 'normal.x' = '0.6x' does not read as its type");
  expect_refused(edit(7, row.substr(0, third) + " 3" + row.substr(row.find(' ', third + 1))), "s.txt:8",
                 "state.normal |n|");
  expect_refused(edit(7, "1 2 3"), "s.txt:8", "3 values, expected");
  expect_refused(edit(4, "contacts 99"), "s.txt:" + std::to_string(lines.size()), "contacts, the header says 99");
  expect_refused(edit(4, "contacts 1"), "s.txt:8", "more contacts than the 1 the header says");
}
