// Two states equal field by field, bit for bit (padding bytes, which a copy need not keep, are
// not compared).
#pragma once

#include <thmc/describe.hpp>

#include <cstring>

namespace thmc_test {

template <class State>
bool same_fields(const State& a, const State& b) {
  bool same = true;
  thmc::for_each_field_of([&](const thmc::FieldInfo&, const auto& x, const auto& y) {
    same = same && std::memcmp(&x, &y, sizeof x) == 0;
  }, a, b);
  return same;
}

}  // namespace thmc_test
