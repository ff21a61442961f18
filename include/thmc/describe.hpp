// thmc: descriptors. What a host needs to know about the library's plain structs, written once:
//
// - fields of a per-contact state: for_each_field(state, visit) calls
//   visit(const FieldInfo&, member&) for every stored field (name, unit, how it changes when the
//   roles of spheres i and j are swapped). Python's dtype, restart files, i <-> j mirroring and
//   state checks are walks over it.
// - parameters of a parameter struct: parameter_table<Params>() lists name, member, unit, valid
//   range and meaning. validate(), the LAMMPS pair_coeff keywords and the reference DEM's config
//   keys are walks over it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "thmc/config.hpp"
#include "thmc/error.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

/// How a stored field transforms when the roles of spheres i and j are swapped.
enum class Mirror : unsigned char {
  keep,    ///< unchanged (scalars, bond constants, twisting moments about the normal)
  negate,  ///< negated (the normal and every vector acting on sphere i)
};

/// Description of one stored field.
struct FieldInfo {
  const char* name;
  const char* unit;  ///< SI unit, "" when dimensionless or a code
  Mirror mirror;
  const char* meaning;
  int codes = 0;     ///< an enum field: the number of valid codes 0 .. codes - 1
};

// ---- fields ----

/// Calls visit(info, field) for every stored field of `state`, `state` const or not. Fields are
/// leaves: Real, Vec3<Real>, std::int64_t or an enum; a nested struct's fields are visited with
/// their names qualified ("bond.normal_stiffness"). Types with fields provide a static
/// `visit_fields(V& visit, S&... s)` template that calls visit(info, s.field...) for each field,
/// each S being one instance of the type's template (over any lane type, thmc/math/lane.hpp),
/// const or not.
template <class State, class Visitor>
void for_each_field(State& state, Visitor&& visit) {
  std::remove_const_t<State>::visit_fields(visit, state);
}

/// The same walk over several states of one layout at once (the same template over different
/// lane types, e.g. a SIMD block and the per-contact states it holds): visit(info, a.f, b.f, ...).
template <class Visitor, class First, class... Rest>
void for_each_field_of(Visitor&& visit, First& first, Rest&... rest) {
  std::remove_const_t<First>::visit_fields(visit, first, rest...);
}

namespace detail {
template <class T>
THMC_HD inline void negate_field(T& v) noexcept {
  if constexpr (std::is_floating_point_v<T>) v = -v;
}
template <class Real>
THMC_HD inline void negate_field(Vec3<Real>& v) noexcept {
  v = -v;
}
}  // namespace detail

/// The state seen from the other sphere (i and j swapped): every `Mirror::negate` field negated.
template <class State>
State mirrored(const State& s) noexcept {
  State t = s;
  for_each_field(t, [](const FieldInfo& f, auto& v) {
    if (f.mirror == Mirror::negate) detail::negate_field(v);
  });
  return t;
}

// ---- parameters ----

/// The valid range of a parameter: lo <= v (lo < v when lo_open), v <= hi (v < hi when hi_open).
/// hi = +infinity leaves it unbounded above.
template <class Real>
struct ParameterRange {
  Real lo;
  Real hi;
  bool lo_open;
  bool hi_open;

  /// The requirement as the error messages say it ("must be > 0", "must be in (-1, 0.5]").
  std::string requirement() const {
    std::ostringstream os;
    if (std::isinf(hi)) {
      os << "must be " << (lo_open ? "> " : ">= ") << detail::shortest_decimal(lo);
    } else {
      os << "must be in " << (lo_open ? '(' : '[') << detail::shortest_decimal(lo) << ", "
         << detail::shortest_decimal(hi) << (hi_open ? ')' : ']');
    }
    return os.str();
  }
  bool contains(Real v) const noexcept {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
};

/// One entry of a parameter table.
template <class Params, class Real>
struct ParameterInfo {
  const char* name;      ///< as it appears in messages, config keys and keywords
  Real Params::*member;
  const char* unit;      ///< SI, "" when dimensionless
  ParameterRange<Real> range;
  const char* meaning;
};

template <class Real>
constexpr ParameterRange<Real> positive() { return {Real(0), Real(HUGE_VAL), true, false}; }
template <class Real>
constexpr ParameterRange<Real> non_negative() { return {Real(0), Real(HUGE_VAL), false, false}; }

/// Parameter structs specialise this: `static constexpr auto table()` returns a std::array of
/// ParameterInfo, and `prefix` is how messages qualify the names ("particle.").
template <class Params>
struct ParameterTable;

/// The table of Params.
template <class Params>
constexpr auto parameter_table() {
  return ParameterTable<Params>::table();
}

/// Checks one value against its entry; throws thmc::invalid_argument naming `qualified_name`.
template <class Params, class Real>
void check_parameter(const ParameterInfo<Params, Real>& info, Real value, const char* qualified_name) {
  detail::require_finite(qualified_name, value, info.unit);
  if (!info.range.contains(value)) detail::throw_invalid(qualified_name, value, info.unit, info.range.requirement());
}

/// Validates every entry of Params' table, names qualified by the table's prefix.
template <class Params>
void validate_table(const Params& p) {
  for (const auto& e : parameter_table<Params>()) {
    const std::string name = std::string(ParameterTable<Params>::prefix) + e.name;
    check_parameter(e, p.*(e.member), name.c_str());
  }
}

// ---- names ----

/// The name of a parameter everywhere (messages, the reference DEM's keys, the LAMMPS pair_coeff
/// keywords): its table's prefix and its name, "particle.youngs_modulus", "bond.poisson_ratio".
template <class Params, class Real>
std::string qualified_name(const ParameterInfo<Params, Real>& info) {
  return std::string(ParameterTable<Params>::prefix) + info.name;
}

namespace detail {
/// Edit distance of a and b: insertions, deletions, substitutions and transpositions of neighbours.
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1] ? 1u : 0u)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}
inline std::string last_component(const std::string& name) {
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}
}  // namespace detail

/// For "did you mean": the name of `names` closest to `name`, a typo away (edit distance at most
/// 2) or the same after its last '.' (a name given without its group, or with another group's);
/// empty when none is close.
inline std::string closest_name(const std::string& name, const std::vector<std::string>& names) {
  std::string best;
  std::size_t distance = 3;
  for (const std::string& n : names) {
    const std::size_t d = detail::edit_distance(name, n);
    if (d < distance) distance = d, best = n;
  }
  if (!best.empty()) return best;
  for (const std::string& n : names)
    if (detail::last_component(n) == detail::last_component(name)) return n;
  return best;
}

// ---- layout fingerprint ----

/// FNV-1a 64, fed in a byte-order-independent way: the hash of layout fingerprints.
struct Fnv1a64 {
  std::uint64_t value = 0xcbf29ce484222325ull;
  void add_bytes(const void* data, std::size_t size) noexcept {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) value = (value ^ p[k]) * 0x100000001b3ull;
  }
  void add(std::uint64_t v) noexcept {  // little-endian bytes on every machine
    unsigned char b[8];
    for (int k = 0; k < 8; ++k) b[k] = static_cast<unsigned char>(v >> (8 * k));
    add_bytes(b, sizeof b);
  }
  void add(const char* text) noexcept {  // with its terminator: ("ab", "c") and ("a", "bc") differ
    for (const char* c = text; *c; ++c) add_bytes(c, 1);
    add_bytes("", 1);
  }
};

/// The layout of a state (or any described record) as its descriptors give it: its size, then per
/// field its name, unit, mirror rule, code count, kind (1 real, 2 integer, 3 enum, 4 vector), size
/// and offset. A field added, removed, renamed, retyped or moved changes it. Hosts that store
/// states as bytes (the LAMMPS pair's restart files, the reference DEM's checkpoints) write it and
/// refuse a file whose fingerprint differs.
template <class S>
std::uint64_t state_layout_fingerprint() noexcept {
  static_assert(std::is_trivially_copyable_v<S>, "thmc::state_layout_fingerprint: a state is plain bytes");
  Fnv1a64 h;
  h.add(sizeof(S));
  const S s{};
  for_each_field(s, [&](const FieldInfo& f, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    const std::uint64_t kind = std::is_floating_point_v<T> ? 1 : std::is_enum_v<T> ? 3 : std::is_integral_v<T> ? 2 : 4;
    h.add(f.name);
    h.add(f.unit);
    h.add(std::uint64_t(f.mirror));
    h.add(std::uint64_t(f.codes));
    h.add(kind);
    h.add(sizeof(T));
    h.add(std::uint64_t(reinterpret_cast<const char*>(&v) - reinterpret_cast<const char*>(&s)));
  });
  return h.value;
}

}  // namespace thmc
