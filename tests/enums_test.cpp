// The enum tables (thmc/enums.hpp): every name round-trips, the values are the codes 0 .. N-1 in
// order (what the state descriptors, the Python IntEnums and the restart formats rely on), and a
// name that is not in a table is refused naming the parameter, the name and the valid names.
#include <thmc/batch.hpp>
#include <thmc/thmc.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

template <class E>
void check_table() {
  const auto& values = thmc::EnumTable<E>::values;
  ASSERT_GT(values.size(), 1u);
  for (std::size_t k = 0; k < values.size(); ++k) {
    EXPECT_EQ(static_cast<std::size_t>(values[k].value), k) << thmc::EnumTable<E>::name << " " << values[k].name;
    E parsed{};
    ASSERT_TRUE(thmc::parse_enum(values[k].name, parsed));
    EXPECT_EQ(parsed, values[k].value);
    EXPECT_STREQ(thmc::to_string(values[k].value), values[k].name);
    for (std::size_t j = 0; j < k; ++j) EXPECT_STRNE(values[j].name, values[k].name);
  }
  E out{};
  EXPECT_FALSE(thmc::parse_enum("no such name", out));
  EXPECT_STREQ(thmc::to_string(static_cast<E>(values.size())), "?");
}

TEST(Enums, EveryTableRoundTrips) {
  check_table<thmc::Zone>();
  check_table<thmc::Normalisation>();
  check_table<thmc::TensileSolver>();
  check_table<thmc::SizeEffectKind>();
  check_table<thmc::FailureSide>();
  check_table<thmc::FailureTerm>();
  check_table<thmc::BondStatus>();
  check_table<thmc::math::RootStatus>();
  check_table<thmc::RadiusMultiplierStatus>();
}

TEST(Enums, ParseRefusesWithTheValidNames) {
  try {
    thmc::parse_enum<thmc::Normalisation>("hydrate.normalisation", "publshed");
    FAIL() << "no exception";
  } catch (const thmc::invalid_argument& e) {
    EXPECT_EQ(e.parameter(), "hydrate.normalisation");
    EXPECT_NE(std::string(e.what()).find("'publshed'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("published, exact or geometric"), std::string::npos) << e.what();
  }
  EXPECT_EQ(thmc::parse_enum<thmc::FailureTerm>("term", "rolling"), thmc::FailureTerm::rolling);
}

TEST(Enums, StateCodesAndBreakageModesComeFromTheTables) {
  using Model = thmc::ContactModel<double, thmc::feature::full>;
  int checked = 0;
  const Model::State state{};
  thmc::for_each_field(state, [&](const thmc::FieldInfo& f, const auto&) {
    const std::string name = f.name;
    const int expected = name == "bond_status" ? 3 : name == "failure_side" ? 2 : name == "failure_term" ? 4 : 0;
    if (expected == 0) return;
    EXPECT_EQ(f.codes, expected) << name;
    ++checked;
  });
  EXPECT_EQ(checked, 3);
  EXPECT_EQ(thmc::BreakageCounts::modes, 8u);
  EXPECT_EQ(thmc::BreakageCounts::mode_name(0), "tension_normal");
  EXPECT_EQ(thmc::BreakageCounts::mode_name(7), "compression_twisting");
  thmc::BreakageCounts c;
  c.by_mode[1][2] = 5;
  EXPECT_EQ(c.mode(6), 5);
  EXPECT_EQ(thmc::BreakageCounts::side_of(6), thmc::FailureSide::compression);
  EXPECT_EQ(thmc::BreakageCounts::term_of(6), thmc::FailureTerm::rolling);
}

}  // namespace
