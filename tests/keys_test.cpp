// thmc/keys.hpp: "key = value" text, numbers as written, the law's parameters by name.
#include <thmc/thmc.hpp>

#include <gtest/gtest.h>

#include <string>

#include "support/expect_invalid.hpp"

namespace {

using Params = thmc::ContactParameters<double>;
using Damped = thmc::ContactModel<double, thmc::feature::full | thmc::feature::damping>;

TEST(Keys, AssignmentsAreOnePerLineWithCommentsAndTheirLineNumbers) {
  const auto a = thmc::parse_assignments("# a scene\n\n particle.friction = 0.3  # inter-particle\nx=1\r\n  \n", "s.cfg");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].key, "particle.friction");
  EXPECT_EQ(a[0].value, "0.3");
  EXPECT_EQ(a[0].origin, "s.cfg:3");
  EXPECT_EQ(a[1].key, "x");
  EXPECT_EQ(a[1].value, "1");
  EXPECT_EQ(a[1].origin, "s.cfg:4");
  EXPECT_EQ(thmc::parse_assignment("a = b = c", "cli").value, "b = c");  // the first '=' splits
  EXPECT_EQ(thmc::parse_assignment("a =", "cli").value, "");
  thmc_test::expect_invalid([] { thmc::parse_assignments("ok = 1\nparticle.friction 0.3\n", "s.cfg"); }, "s.cfg:2",
                            "expected key = value, got 'particle.friction 0.3'");
  thmc_test::expect_invalid([] { thmc::parse_assignment(" = 3", "cli"); }, "cli", "expected key = value");
}

TEST(Keys, ANumberIsTheWholeTextAndFinite) {
  EXPECT_EQ(thmc::parse_number("30"), 30.0);
  EXPECT_EQ(thmc::parse_number("-1.5e-3"), -1.5e-3);
  EXPECT_EQ(thmc::parse_number("0x10"), 16.0);  // what strtod reads, as C and LAMMPS do
  for (const char* text : {"", " 3", "3 ", "3 wt%", "3wt%", "nan", "inf", "-inf", "1e400", "abc", "1,5"})
    EXPECT_FALSE(thmc::parse_number(text).has_value()) << "'" << text << "'";
}

TEST(Keys, TheLawsParametersByTheirQualifiedNames) {
  // One key per entry of each part's table, in table order, named as the tables name them.
  const auto keys = thmc::parameter_keys<double>(static_cast<const Params*>(nullptr));
  std::vector<std::string> expected;
  for (const auto& e : thmc::parameter_table<thmc::ParticleParameters<double>>()) expected.push_back(thmc::qualified_name(e));
  for (const auto& e : thmc::parameter_table<thmc::BondParameters<double>>()) expected.push_back(thmc::qualified_name(e));
  EXPECT_EQ(thmc::key_names(keys), expected);
  const auto damped = thmc::parameter_keys<double>(static_cast<const Damped::Parameters*>(nullptr));
  EXPECT_EQ(damped.size(), expected.size() + 2);
  EXPECT_EQ(damped.back().name, "damping.tangential_coefficient");

  Params p;
  thmc::set_parameter(p, "particle.friction", "0.3");
  thmc::set_parameter(p, "bond.poisson_ratio", "0.25");
  EXPECT_EQ(p.particle.friction, 0.3);
  EXPECT_EQ(p.bond.poisson_ratio, 0.25);
  Damped::Parameters d;
  thmc::set_parameter(d, "damping.normal_coefficient", "0.1");
  EXPECT_EQ(d.damping.normal_coefficient, 0.1);
}

TEST(Keys, AWrongNameNumberOrValueIsRefusedNamingTheKey) {
  Params p;
  const Params defaults;
  using thmc_test::expect_invalid;
  expect_invalid([&] { thmc::set_parameter(p, "particle.fricton", "0.3"); }, "particle.fricton",
                 "unknown parameter 'particle.fricton' (did you mean 'particle.friction'?)");
  expect_invalid([&] { thmc::set_parameter(p, "friction", "0.3"); }, "friction", "did you mean 'particle.friction'?");
  expect_invalid([&] { thmc::set_parameter(p, "grain.youngs_modulus", "7e8"); }, "grain.youngs_modulus",
                 "did you mean 'particle.youngs_modulus'?");
  expect_invalid([&] { thmc::set_parameter(p, "particle.youngs_modulus", "700 MPa"); }, "particle.youngs_modulus",
                 "= '700 MPa': not a number: 'MPa' after 700 (give the number alone, in Pa)");
  expect_invalid([&] { thmc::set_parameter(p, "particle.friction", "abc"); }, "particle.friction",
                 "= 'abc': not a number");
  expect_invalid([&] { thmc::set_parameter(p, "particle.friction", "1e999"); }, "particle.friction",
                 "= '1e999': out of the range of a double");
  expect_invalid([&] { thmc::set_parameter(p, "particle.friction", "nan"); }, "particle.friction",
                 "= 'nan': must be finite");
  expect_invalid([&] { thmc::set_parameter(p, "particle.friction", "-1"); }, "particle.friction", "= -1 (must be >= 0)");
  expect_invalid([&] { thmc::set_parameter(p, "particle.youngs_modulus", "7e14"); }, "particle.youngs_modulus",
                 "= 7e+14 Pa (must be at most 1e+13 Pa in magnitude");
  expect_invalid([&] { thmc::set_parameter(p, "bond.poisson_ratio", "0.5000001"); }, "bond.poisson_ratio",
                 "must be in (-1, 0.5]");
  // Nothing was set by the refused assignments.
  EXPECT_EQ(p.particle.friction, defaults.particle.friction);
  EXPECT_EQ(p.particle.youngs_modulus, defaults.particle.youngs_modulus);
  EXPECT_EQ(p.bond.poisson_ratio, defaults.bond.poisson_ratio);
}

}  // namespace
