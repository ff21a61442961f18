// Shared pieces of the libFuzzer targets: decoding the fuzz input into numbers (raw bit patterns,
// special values, and values in plausible ranges so the valid branches are reached) and the
// contract checks (a checked function either throws thmc::invalid_argument or returns finite
// values).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <thmc/error.hpp>
#include <type_traits>
#include <typeinfo>
#include <vector>

namespace fuzz {

/// With FUZZ_TRACE=1 in the environment every drawn number is recorded and printed with a
/// finding (for reproducing one by hand).
inline std::vector<double>& trace() {
  static std::vector<double> values;
  return values;
}
inline bool tracing() {
  static const bool on = std::getenv("FUZZ_TRACE") != nullptr || std::getenv("FUZZ_SURVEY") != nullptr;
  return on;
}
inline double traced(double v) {
  if (tracing()) trace().push_back(v);
  return v;
}

/// Reads the fuzz input front to back; past its end every read returns zeros.
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) { trace().clear(); }

  std::size_t left() const { return size_ - at_; }
  bool done() const { return at_ >= size_; }

  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : std::uint8_t(0); }

  std::uint64_t bits64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t(byte()) << (8 * i);
    return v;
  }
  std::uint32_t bits32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t(byte()) << (8 * i);
    return v;
  }

  /// Any double: the next 8 bytes as its bit pattern (NaN, inf, subnormals included).
  double raw() {
    const std::uint64_t b = bits64();
    double d;
    std::memcpy(&d, &b, sizeof d);
    return d;
  }

  /// A number in [0, 1] from the next 4 bytes.
  double unit() { return double(bits32()) / double(0xffffffffu); }

  /// One of the values that break numerical code.
  double special() {
    static const double table[] = {0.0,
                                   -0.0,
                                   1.0,
                                   -1.0,
                                   std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<double>::quiet_NaN(),
                                   std::numeric_limits<double>::denorm_min(),
                                   -std::numeric_limits<double>::denorm_min(),
                                   std::numeric_limits<double>::min(),
                                   std::numeric_limits<double>::max(),
                                   -std::numeric_limits<double>::max(),
                                   std::numeric_limits<double>::epsilon(),
                                   1e-300,
                                   1e300,
                                   -1e300,
                                   std::numeric_limits<float>::max(),
                                   std::numeric_limits<float>::min(),
                                   std::numeric_limits<float>::denorm_min(),
                                   0.5,
                                   1.0 - 1e-16,
                                   1.0 + 2.3e-16};
    return table[byte() % (sizeof table / sizeof table[0])];
  }

  /// Mostly a value in [lo, hi] (uniform, or log-uniform when both are > 0, or an end point,
  /// or an end point moved outwards by one ulp), sometimes a raw bit pattern or a special value.
  double real(double lo, double hi) { return traced(real_untraced(lo, hi)); }
  /// A value inside [lo, hi] (never raw): for inputs that must stay valid.
  double within(double lo, double hi) { return traced(within_untraced(lo, hi)); }

 private:
  double real_untraced(double lo, double hi) {
    const std::uint8_t mode = byte();
    switch (mode % 16) {
      case 0:
        return raw();
      case 1:
        return special();
      case 2:
        return std::nextafter(lo, -HUGE_VAL);
      case 3:
        return std::nextafter(hi, HUGE_VAL);
      case 4:
        return lo;
      case 5:
        return hi;
      case 6:
        if (lo > 0 && hi > lo) return lo * std::pow(hi / lo, unit());
        [[fallthrough]];
      case 7:
        if (lo > 0 && hi > lo) return lo * std::pow(hi / lo, unit());
        [[fallthrough]];
      default: {
        const double v = lo + (hi - lo) * unit();
        return std::isfinite(v) ? v : lo;
      }
    }
  }

  double within_untraced(double lo, double hi) {
    const std::uint8_t mode = byte();
    if (mode % 4 == 0 && lo > 0 && hi > lo) return lo * std::pow(hi / lo, unit());
    return lo + (hi - lo) * unit();
  }

 public:
  /// An integer in [0, n).
  unsigned choice(unsigned n) { return n == 0 ? 0u : unsigned(byte()) % n; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

/// d in Real: rounded, out-of-range magnitudes become infinities (no undefined conversion).
template <class Real>
Real to_real(double d) {
  if (std::isfinite(d) && std::fabs(d) > double(std::numeric_limits<Real>::max()))
    return d > 0 ? std::numeric_limits<Real>::infinity() : -std::numeric_limits<Real>::infinity();
  return static_cast<Real>(d);
}

/// Thrown by fail() in survey mode (FUZZ_SURVEY=<directory>): the run goes on after a finding,
/// and the first input of each distinct finding is written to that directory.
struct Finding {};

inline const char* survey_directory() {
  static const char* dir = std::getenv("FUZZ_SURVEY");
  return dir;
}
inline bool surveying() { return survey_directory() != nullptr; }

/// The input being run (for survey mode).
struct CurrentInput {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};
inline CurrentInput& current_input() {
  static CurrentInput c;
  return c;
}

/// A finding: prints what and where, then aborts (libFuzzer saves the input). In survey mode it
/// prints each distinct finding once, with the drawn numbers, and the run goes on.
[[noreturn]] inline void fail(const char* function, const char* what, long double value = 0.0L) {
  if (surveying()) {
    static std::vector<std::string> seen;
    const std::string key = std::string(function) + ": " + what;
    bool known = false;
    for (const std::string& k : seen) known = known || k == key;
    if (!known) {
      seen.push_back(key);
      std::fprintf(stderr, "\n==== finding %s (value %.21Lg)\n==== drawn:", key.c_str(), value);
      for (double v : trace()) std::fprintf(stderr, " %.17g", v);
      std::fprintf(stderr, "\n");
      std::string file = std::string(survey_directory()) + "/finding-" + std::to_string(seen.size());
      if (std::FILE* f = std::fopen(file.c_str(), "wb")) {
        std::fwrite(current_input().data, 1, current_input().size, f);
        std::fclose(f);
        std::fprintf(stderr, "==== input: %s\n", file.c_str());
      }
    }
    throw Finding{};
  }
  std::fprintf(stderr, "\n==== contract violation in %s: %s (value %.21Lg)\n", function, what, value);
  if (tracing()) {
    std::fprintf(stderr, "==== drawn numbers:");
    for (double v : trace()) std::fprintf(stderr, " %.17g", v);
    std::fprintf(stderr, "\n");
  }
  std::fflush(stderr);
  std::abort();
}

/// Runs one input; in survey mode a finding ends the input, not the run.
template <class F>
int run_input(const std::uint8_t* data, std::size_t size, F&& f) {
  current_input() = {data, size};
  try {
    f();
  } catch (const Finding&) {
  }
  return 0;
}

template <class T>
void expect_finite(const char* function, const char* field, T value) {
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) fail(function, field, static_cast<long double>(value));
  }
}

/// Runs f(): a thmc::invalid_argument with a message naming its parameter is an accepted
/// outcome; any other exception is a finding. Returns true when f returned normally.
template <class F>
bool call_checked(const char* function, F&& f) {
  try {
    f();
    return true;
  } catch (const Finding&) {
    throw;
  } catch (const thmc::invalid_argument& e) {
    const std::string message = e.what();
    if (e.parameter().empty()) fail(function, "invalid_argument without a parameter name");
    if (message.rfind("thmc: invalid ", 0) != 0) fail(function, "invalid_argument message not 'thmc: invalid ...'");
    if (message.find(e.parameter()) == std::string::npos) fail(function, "message does not name the parameter");
    return false;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\n==== %s threw a %s: %s\n", function, typeid(e).name(), e.what());
    fail(function, "exception other than thmc::invalid_argument");
  } catch (...) {
    fail(function, "non-standard exception");
  }
}

}  // namespace fuzz

#define FUZZ_FINITE(function, expr) ::fuzz::expect_finite(function, #expr, (expr))
