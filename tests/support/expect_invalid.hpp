// Test helper: f() must throw thmc::invalid_argument naming `parameter` (in parameter() and in
// the message), and the message must contain `also` when given.
#pragma once

#include <thmc/error.hpp>

#include <gtest/gtest.h>

#include <string>

namespace thmc_test {

template <class F>
void expect_invalid(F&& f, const std::string& parameter, const std::string& also = "") {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one naming " << parameter;
  } catch (const thmc::invalid_argument& e) {
    EXPECT_EQ(e.parameter(), parameter);
    EXPECT_NE(std::string(e.what()).find(parameter), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(also), std::string::npos) << e.what();
  }
}

}  // namespace thmc_test
