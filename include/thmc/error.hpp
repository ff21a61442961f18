// thmc: the exception thrown by checked (host) entry points on invalid input.
//
// Every message names the parameter, its value and unit, and the requirement, e.g.
//   "thmc: invalid temperature T = -1 K (must be > 0)".
// thmc::invalid_argument derives from std::invalid_argument (pybind11 turns it into ValueError).
// Kernels never throw: they are noexcept and trust input validated once.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

namespace thmc {

class invalid_argument : public std::invalid_argument {
public:
  invalid_argument(std::string parameter, long double value, const std::string& message)
      : std::invalid_argument(message), parameter_(std::move(parameter)), value_(value) {}
  /// Name of the offending parameter, as in the message.
  const std::string& parameter() const noexcept { return parameter_; }
  /// The rejected value.
  long double value() const noexcept { return value_; }

private:
  std::string parameter_;
  long double value_;
};

/// The shortest decimal form of value that reads back to the same number, as std::to_chars gives
/// it (0.6, not 0.59999999999999998; 30, not 3e+01); doubles are read back as doubles. Every
/// message of the library and its hosts prints numbers with it.
inline std::string shortest_decimal(long double value) {
  char text[64];
  const bool is_double = static_cast<long double>(static_cast<double>(value)) == value;
  const std::to_chars_result r = is_double ? std::to_chars(text, text + sizeof text, static_cast<double>(value))
                                           : std::to_chars(text, text + sizeof text, value);
  return std::string(text, r.ptr);
}

namespace detail {
using thmc::shortest_decimal;

[[noreturn]] inline void throw_invalid(const char* parameter, long double value, const char* unit,
                                       const std::string& requirement) {
  std::ostringstream os;
  os << "thmc: invalid " << parameter << " = " << shortest_decimal(value);
  if (unit != nullptr && unit[0] != '\0') os << ' ' << unit;
  os << " (" << requirement << ')';
  throw invalid_argument(parameter, value, os.str());
}

template <class Real>
void require_finite(const char* parameter, Real value, const char* unit) {
  if (!std::isfinite(value)) throw_invalid(parameter, value, unit, "must be finite");
}

template <class Real>
void require_positive(const char* parameter, Real value, const char* unit) {
  require_finite(parameter, value, unit);
  if (!(value > Real(0))) throw_invalid(parameter, value, unit, "must be > 0");
}

template <class Real>
void require_non_negative(const char* parameter, Real value, const char* unit) {
  require_finite(parameter, value, unit);
  if (!(value >= Real(0))) throw_invalid(parameter, value, unit, "must be >= 0");
}

/// lo <= value <= hi (closed) or lo < value <= hi when lo_open.
template <class Real>
void require_in_range(const char* parameter, Real value, Real lo, Real hi, const char* unit,
                      bool lo_open = false) {
  require_finite(parameter, value, unit);
  const bool ok = (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok) {
    std::ostringstream os;
    os << "must be in " << (lo_open ? '(' : '[') << shortest_decimal(lo) << ", " << shortest_decimal(hi) << ']';
    throw_invalid(parameter, value, unit, os.str());
  }
}

/// Arguments that pass their own checks can still lie beyond the range where a result is
/// representable (a product that overflows, a quotient of underflowed values): the checked layer
/// then throws instead of returning an infinity or a NaN.
template <class Real>
void require_finite_result(const char* function, Real result) {
  if (!std::isfinite(result)) {
    const std::string name = std::string("result of ") + function;
    throw_invalid(name.c_str(), result, "",
                  "must be finite: the arguments lie beyond the range where it is representable");
  }
}

/// `result`, after require_finite_result.
template <class Real>
Real finite_result(const char* function, Real result) {
  require_finite_result(function, result);
  return result;
}

}  // namespace detail
}  // namespace thmc
