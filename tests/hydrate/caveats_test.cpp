// The fitted range of the correlations (thmc/hydrate/caveats.hpp, docs/physics.md 17): an accepted
// environment outside the data is a status, each cause reported once by CaveatLog.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "thmc/hydrate.hpp"

namespace {

// T0(w) = 273 K / f(w), f = 1 + 0.00253 (w/3) + 0.00059 (w/3)^2 (eqs. 19/20), written out here.
double kink(double w) { return 273.0 / (1.0 + 0.00253 * (w / 3.0) + 0.00059 * (w / 3.0) * (w / 3.0)); }

std::vector<std::string> names(thmc::Caveats c) {
  std::vector<std::string> out;
  c.for_each([&out](thmc::Caveat k) { out.emplace_back(thmc::to_string(k)); });
  return out;
}

}  // namespace

TEST(Caveats, NoneInsideTheData) {
  for (double w : {0.0, 3.0, 10.0, 24.0})
    for (double T : {kink(w) + 1e-6, 278.0, 290.0}) EXPECT_TRUE(thmc::domain::caveats(T, w).empty()) << T << " " << w;
  // Pure water's ice branch is eq. 15 itself, fitted on Fig. 4's data.
  EXPECT_TRUE(thmc::domain::caveats(200.0, 0.0).empty());
}

TEST(Caveats, SalinityAboveTheMostSalineSeries) {
  EXPECT_EQ(names(thmc::domain::caveats(290.0, 24.01)), std::vector<std::string>{"salinity_above_data"});
  EXPECT_EQ(names(thmc::domain::caveats(290.0, 26.4)), std::vector<std::string>{"salinity_above_data"});
}

TEST(Caveats, SalineIceBranchBelowTheKinkOnly) {
  for (double w : {0.5, 3.0, 17.0}) {
    const double t0 = kink(w);
    EXPECT_NEAR(thmc::kink_temperature(w), t0, 1e-12 * t0);
    EXPECT_EQ(names(thmc::domain::caveats(t0 - 1e-6, w)), std::vector<std::string>{"saline_ice_branch"}) << w;
    EXPECT_TRUE(thmc::domain::caveats(t0 + 1e-6, w).empty()) << w;
  }
  EXPECT_EQ(names(thmc::domain::caveats(250.0, 25.0)),
            (std::vector<std::string>{"salinity_above_data", "saline_ice_branch"}));
  const thmc::Environment<double> env{250.0, 10e6, 3.0};
  EXPECT_TRUE(thmc::domain::caveats(env).has(thmc::Caveat::saline_ice_branch));
}

TEST(Caveats, TheLogReportsEachCauseOnce) {
  thmc::CaveatLog log;
  EXPECT_TRUE(log.first_seen(thmc::domain::caveats(278.0, 3.0)).empty());
  EXPECT_EQ(names(log.first_seen(thmc::domain::caveats(250.0, 3.0))), std::vector<std::string>{"saline_ice_branch"});
  EXPECT_TRUE(log.first_seen(thmc::domain::caveats(240.0, 10.0)).empty());  // same cause again
  EXPECT_EQ(names(log.first_seen(thmc::domain::caveats(240.0, 25.0))), std::vector<std::string>{"salinity_above_data"});
  EXPECT_EQ(names(log.seen()), (std::vector<std::string>{"salinity_above_data", "saline_ice_branch"}));
}

TEST(Caveats, EachCauseIsExplained) {
  for (const auto& e : thmc::EnumTable<thmc::Caveat>::values) {
    const std::string text = thmc::domain::explain(e.value);
    EXPECT_GT(text.size(), 40u) << e.name;
    EXPECT_EQ(text.find('?'), std::string::npos) << e.name;
  }
  EXPECT_NE(std::string(thmc::domain::explain(thmc::Caveat::salinity_above_data)).find("24 wt%"), std::string::npos);
}
