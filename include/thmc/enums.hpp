// thmc: names of enum values, written once per enum. An enum's header specialises EnumTable:
//
//   template <> struct EnumTable<FailureSide> {
//     static constexpr const char* name = "FailureSide";
//     static constexpr const char* doc = "...";
//     static constexpr std::array<EnumName<FailureSide>, 2> values{{{"tension", FailureSide::tension}, ...}};
//   };
//
// and to_string, parse_enum, enum_count, the state descriptors' code counts, the Python IntEnum
// classes, the LAMMPS keywords and the reference DEM's config values are all read from it.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "thmc/error.hpp"

namespace thmc {

/// How every enum of the library is stored (in states, results and Python arrays): one unsigned
/// byte, codes 0 .. enum_count - 1.
using Code = std::uint8_t;

/// One named value of an enum.
template <class E>
struct EnumName {
  const char* name;
  E value;
};

/// Specialised by every enum of the library (name, doc, values in code order).
template <class E>
struct EnumTable;

/// Number of named values of E (a state field of type E takes codes 0 .. enum_count - 1).
template <class E>
constexpr std::size_t enum_count() noexcept {
  return EnumTable<E>::values.size();
}

/// The name of v ("?" for a value outside the table).
template <class E>
constexpr const char* to_string(E v) noexcept {
  for (const auto& e : EnumTable<E>::values)
    if (e.value == v) return e.name;
  return "?";
}

/// The value named `name`; false when no value has that name.
template <class E>
constexpr bool parse_enum(std::string_view name, E& out) noexcept {
  for (const auto& e : EnumTable<E>::values)
    if (name == e.name) {
      out = e.value;
      return true;
    }
  return false;
}

/// "a, b or c": the names of E, for messages.
template <class E>
std::string enum_names() {
  std::string s;
  const auto& v = EnumTable<E>::values;
  for (std::size_t k = 0; k < v.size(); ++k) s += (k == 0 ? "" : k + 1 == v.size() ? " or " : ", ") + std::string(v[k].name);
  return s;
}

/// The value named `name`, or thmc::invalid_argument naming `parameter`, the name given and the
/// valid names.
template <class E>
E parse_enum(const char* parameter, std::string_view name) {
  E v{};
  if (!parse_enum(name, v))
    throw invalid_argument(parameter, static_cast<long double>(NAN),
                           std::string(parameter) + " = '" + std::string(name) + "': must be " + enum_names<E>() + " (" +
                               EnumTable<E>::name + ")");
  return v;
}

namespace detail {
/// Throws thmc::invalid_argument naming `parameter` unless v is a named value of E ("must be a, b
/// or c"): for enum arguments a caller may have cast from an integer.
template <class E>
void require_named(const char* parameter, E v) {
  if (to_string(v)[0] == '?')
    throw_invalid(parameter, static_cast<long double>(static_cast<int>(v)), "", "must be " + enum_names<E>());
}
}  // namespace detail

}  // namespace thmc
