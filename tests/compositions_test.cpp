// The one list of named compositions: unique names, each found by name, an unknown name refused
// with the list.
#include <thmc/compositions.hpp>

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <type_traits>

#include "support/expect_invalid.hpp"

namespace {

TEST(Compositions, NamesAreUniqueAndEachIsFoundByName) {
  std::set<std::string> names;
  int count = 0;
  thmc::for_each_composition([&](auto c) {
    using C = decltype(c);
    ++count;
    EXPECT_TRUE(names.insert(C::name).second) << C::name;
    EXPECT_NE(std::string(C::doc), "") << C::name;
    bool same = false;
    thmc::with_composition(C::name, [&](auto found) { same = std::is_same_v<decltype(found), C>; });
    EXPECT_TRUE(same) << C::name;
    static_assert(std::is_trivially_copyable_v<typename C::template law<double>::State>);
  });
  EXPECT_EQ(count, int(std::tuple_size_v<thmc::compositions::List>));
  EXPECT_EQ(thmc::composition_names(), "particle_only, full, all, all_energy, hertz_mindlin, damped");
  // The hosts' choices are in the list.
  static_assert(std::is_same_v<thmc::compositions::All::law<double>, thmc::ContactModel<double, thmc::feature::all>>);
}

TEST(Compositions, AnUnknownNameIsRefusedWithTheList) {
  thmc_test::expect_invalid([] { thmc::with_composition("ful", [](auto) {}); }, "composition",
                            "unknown composition 'ful' (one of particle_only, full, all, all_energy, hertz_mindlin, damped)");
}

}  // namespace
