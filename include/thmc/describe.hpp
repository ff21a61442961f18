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
  bool direction = false;  ///< a unit vector, or zero where there is none yet (the contact normal)
  /// A constant of the bond: set when it forms (and by update_environment), never by a step. The
  /// rest of a state is its history, which every step may change.
  bool per_bond = false;
};

// ---- physical ranges ----

/// The physical range of every quantity of one SI unit that a state, kinematics, time step or
/// parameter holds: |v| <= limit (each component of a vector), and v = 0 or |v| >= floor (the
/// floor keeps quotients by stiffnesses and moduli finite). validate_state, validate(kinematics),
/// validate_time_step and validate(params) refuse values outside it; inside it the unchecked
/// kernels' results are finite, in double and in float (docs/physics.md section 17, "Physical
/// ranges"; tests/fuzz: fuzz_kernel runs FUZZ_STRICT).
struct UnitRange {
  const char* unit;
  double limit;
  double floor;
  const char* basis;  ///< what the bounds leave room for
};

/// One row per unit (an unlisted unit has no bound but finiteness).
inline constexpr UnitRange unit_ranges[] = {
    {"m", 1e4, 0, "lengths: radii, gaps and positions of grains and domains up to 10 km"},
    {"m/s", 1e4, 0, "velocities: beyond any impact of grains (the speed of sound in rock is 6e3 m/s)"},
    {"rad/s", 1e10, 0, "angular velocities: a 1 um grain whose surface moves at 1e4 m/s"},
    {"s", 1, 0, "time steps: a second (explicit steps of grain contacts are microseconds)"},
    {"N", 1e12, 0, "forces: the weight of a 300 m block of rock"},
    {"N m", 1e12, 0, "moments: a force of 1e12 N on a lever of 1 m"},
    {"N/m", 1e16, 1e-14, "stiffnesses: 2 E R for E = 1e12 Pa (diamond) and R = 5 km; above 1e-14 N/m"},
    {"N m/rad", 1e16, 1e-14, "rotational stiffnesses: as the stiffnesses"},
    {"Pa", 1e13, 1e-3, "moduli and strengths: ten times diamond's modulus; a solid's modulus above 1 mPa"},
    {"", 1e6, 1e-6, "dimensionless parameters (ratios, coefficients): between 1e-6 and 1e6, or 0"},
};

namespace detail {
constexpr bool same_text(const char* a, const char* b) noexcept {
  while (*a != '\0' && *a == *b) ++a, ++b;
  return *a == *b;
}
}  // namespace detail

/// The row of unit_ranges for `unit`; {unit, +inf, 0} for a unit without one.
constexpr UnitRange unit_range(const char* unit) noexcept {
  for (const UnitRange& r : unit_ranges)
    if (detail::same_text(r.unit, unit)) return r;
  return {unit, HUGE_VAL, 0, "finite"};
}

/// Whether a finite magnitude |v| lies in r.
constexpr bool in_unit_range(double magnitude, const UnitRange& r) noexcept {
  return magnitude <= r.limit && (magnitude == 0 || magnitude >= r.floor);
}

/// The requirement of r as the messages say it.
inline std::string unit_range_requirement(const UnitRange& r) {
  std::string s = "must be at most " + detail::shortest_decimal(r.limit) + (r.unit[0] ? " " : "") + r.unit +
                  " in magnitude";
  if (r.floor > 0)
    s += ", and 0 or at least " + detail::shortest_decimal(r.floor) + (r.unit[0] ? " " : "") + r.unit;
  return s + " (the physical range of " + (r.unit[0] ? r.unit : "dimensionless") + " quantities: " + r.basis +
         "; docs/physics.md section 17)";
}

/// A direction field's tolerance: | |n|^2 - 1 | <= direction_tolerance (float rounding is 1e-7).
inline constexpr double direction_tolerance = 1e-4;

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

/// In a type's visit_fields: visits the fields of a nested described struct (one member of each
/// s) with their names qualified, "<prefix><name>" ("size_effect.kind"). The name lives for the
/// call of visit (a visitor that keeps names copies them).
template <class V, class First, class... Rest>
void visit_nested(V& visit, const char* prefix, First& first, Rest&... rest) {
  auto qualified = [&visit, prefix](FieldInfo f, auto&... v) {
    const std::string name = std::string(prefix) + f.name;
    f.name = name.c_str();
    visit(f, v...);
  };
  std::remove_const_t<First>::visit_fields(qualified, first, rest...);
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

/// Why `value` is not a value of the parameter `info` (finite, its table's range, then its unit's
/// physical range); empty when it is one.
template <class Params, class Real>
std::string parameter_problem(const ParameterInfo<Params, Real>& info, Real value) {
  if (!std::isfinite(value)) return "must be finite";
  if (!info.range.contains(value)) return info.range.requirement();
  const UnitRange physical = unit_range(info.unit);
  if (!in_unit_range(std::fabs(double(value)), physical)) return unit_range_requirement(physical);
  return "";
}

/// Checks one value against its entry and its unit's physical range; throws
/// thmc::invalid_argument naming `qualified_name`.
template <class Params, class Real>
void check_parameter(const ParameterInfo<Params, Real>& info, Real value, const char* qualified_name) {
  const std::string why = parameter_problem(info, value);
  if (!why.empty()) detail::throw_invalid(qualified_name, value, info.unit, why);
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
