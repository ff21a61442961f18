// thmc: what every host of the contact law writes around it, written once (docs/physics.md
// sections 1, 3, 5 and 11): the surface gap, bond formation, the "broke in this step" event with
// its side and term, breakage counters by mode, the eq. 25 split of the contact stress into its
// bond and grain parts, the tally of the energy budget, a frame for a sphere on a plane, and a
// checked step that validates kinematics and state before calling the noexcept kernel.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstddef>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <utility>
#include <string>
#include <type_traits>
#include <vector>

#include "thmc/bond/geometry.hpp"
#include "thmc/bond/properties.hpp"
#include "thmc/config.hpp"
#include "thmc/describe.hpp"
#include "thmc/error.hpp"
#include "thmc/hydrate/properties.hpp"
#include "thmc/law.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

/// Surface gap |x_j - x_i| - r_i - r_j (m), < 0 when the spheres overlap; the same expression as
/// contact_frame, so a host's "touching" agrees with the law's to the bit (and is symmetric in i, j).
template <class Real>
THMC_HD inline Real surface_gap(const Vec3<Real>& position_i, const Vec3<Real>& position_j, Real radius_i,
                                Real radius_j) noexcept {
  return norm(position_j - position_i) - (radius_i + radius_j);
}

/// A pair that could hold a bond of the widest kind (lambda = 1): g <= m_cri 2 min(r1, r2). The
/// candidates of the S_MH -> lambda solve (solve_radius_multiplier) before lambda is known.
template <class Real>
THMC_HD inline bool bond_candidate(Real r1, Real r2, Real gap, Real critical_slenderness) noexcept {
  return unchecked::forms_bond(r1, r2, gap, Real(1), critical_slenderness);
}

/// Creates the bond of one pair at hydrate formation when forms_bond holds (eqs. 10-13):
/// returns true and writes the bonded state; leaves `state` unchanged otherwise.
template <class Model, class Real>
bool form_bond(typename Model::State& state, Real r1, Real r2, Real gap, const BondParameters<Real>& bond,
               const HydrateProperties<Real>& hydrate) {
  static_assert(Model::has_bond, "thmc::form_bond needs a model with the bond part");
  if (Model::bonded(state)) return false;
  if (!forms_bond(r1, r2, gap, bond.radius_multiplier, bond.critical_slenderness)) return false;
  state = Model::create_bond(state, bond_properties(r1, r2, gap, bond, hydrate), hydrate.youngs_modulus);
  return true;
}

/// What happened to a bond in one step (its mode from the bond part's failure criterion).
template <class Real, class Criterion = EllipticEnvelope>
struct BondEvent {
  bool broke = false;                ///< intact before the step, broken after it
  typename Criterion::Side side{};   ///< valid when broke
  typename Criterion::Term term{};   ///< valid when broke
  Real normal_force = Real(0);       ///< F_n,b (N, compression > 0) before the step: its sign tells tension from compression
};

namespace detail {
template <class Bond, class = void> struct criterion_of { using type = EllipticEnvelope; };
template <class Bond> struct criterion_of<Bond, std::void_t<typename Bond::Criterion>> {
  using type = typename Bond::Criterion;
};
}  // namespace detail
/// The failure criterion of a law's bond part (EllipticEnvelope for a law without one).
template <class Model>
using criterion_of = typename detail::criterion_of<typename Model::bond_part>::type;

/// The event between the state before a step and the state after it.
template <class Model>
THMC_HD auto bond_event(const typename Model::State& before, const typename Model::State& after) noexcept {
  using Real = std::remove_cv_t<std::remove_reference_t<decltype(before.normal.x)>>;
  BondEvent<Real, criterion_of<Model>> e;
  if constexpr (Model::has_bond) {
    e.broke = before.bond_status == BondStatus::intact && after.bond_status == BondStatus::broken;
    if (e.broke) {
      e.side = after.failure_side;
      e.term = after.failure_term;
      e.normal_force = before.bond_normal_force;
    }
  }
  return e;
}

/// Broken bonds by failure mode (side x term of the criterion's tables; eq. 5: 2 x 4), and by the
/// sign of F_n,b before failure.
template <class Criterion>
struct BreakageCountsOf {
  using Side = typename Criterion::Side;
  using Term = typename Criterion::Term;
  static constexpr std::size_t sides = enum_count<Side>();
  static constexpr std::size_t terms = enum_count<Term>();
  static constexpr std::size_t modes = sides * terms;  ///< failure modes: side x term

  std::int64_t by_mode[sides][terms] = {};  ///< [Side][Term]
  std::int64_t compressed = 0;              ///< broken while F_n,b > 0

  /// Mode k (0 .. modes - 1, side-major: the order of by_mode) and its name ("tension_shear").
  static constexpr Side side_of(std::size_t k) noexcept { return EnumTable<Side>::values[k / terms].value; }
  static constexpr Term term_of(std::size_t k) noexcept { return EnumTable<Term>::values[k % terms].value; }
  static std::string mode_name(std::size_t k) {
    return std::string(to_string(side_of(k))) + "_" + to_string(term_of(k));
  }
  std::int64_t mode(std::size_t k) const noexcept { return by_mode[k / terms][k % terms]; }

  template <class Real>
  void add(const BondEvent<Real, Criterion>& e) noexcept {
    if (!e.broke) return;
    ++by_mode[static_cast<int>(e.side)][static_cast<int>(e.term)];
    compressed += e.normal_force > Real(0);
  }
  std::int64_t on_side(Side s) const noexcept {
    std::int64_t n = 0;
    for (std::int64_t c : by_mode[static_cast<int>(s)]) n += c;
    return n;
  }
  std::int64_t total() const noexcept {
    std::int64_t n = 0;
    for (std::size_t k = 0; k < modes; ++k) n += mode(k);
    return n;
  }
  BreakageCountsOf& operator+=(const BreakageCountsOf& o) noexcept {
    for (std::size_t s = 0; s < sides; ++s)
      for (std::size_t t = 0; t < terms; ++t) by_mode[s][t] += o.by_mode[s][t];
    compressed += o.compressed;
    return *this;
  }
};
/// The breakage counts of eq. 5 (EllipticEnvelope: 2 sides x 4 terms).
using BreakageCounts = BreakageCountsOf<EllipticEnvelope>;

/// Sums of f (x) l over contacts (eq. 25, N m), split into the bond part and the grain part;
/// divide by the volume for the stress. Components xx, yy, zz, xy, xz, yz; tension negative
/// (f is the force on j, l = x_j - x_i).
template <class Real>
struct StressSums {
  Real bond[6] = {};
  Real grain[6] = {};

  /// Adds one contact: its forces and branch vector x_j - x_i (m).
  THMC_HD void add(const ContactForces<Real>& f, const Vec3<Real>& branch) noexcept {
    add_to(bond, -f.bond_force_i, branch);
    add_to(grain, f.bond_force_i - f.force_i, branch);
  }

 private:
  THMC_HD static void add_to(Real* s, const Vec3<Real>& f, const Vec3<Real>& d) noexcept {
    s[0] += f.x * d.x;
    s[1] += f.y * d.y;
    s[2] += f.z * d.z;
    s[3] += Real(0.5) * (f.x * d.y + f.y * d.x);
    s[4] += Real(0.5) * (f.x * d.z + f.z * d.x);
    s[5] += Real(0.5) * (f.y * d.z + f.z * d.y);
  }
};

/// A run's energy budget (docs/physics.md section 16), in double whatever the law's Real: the
/// law's increments (feature::energy_budget) summed over contacts and steps, and the change of
/// stored energy by update_environment (stored_energy after less before). Its balance:
///   boundary work = dKE + dU + dissipated() - stiffness_change - environment (+ the host's own losses).
struct EnergyTally {
  EnergyIncrements<double> law{};  ///< sums of the steps' increments (J)
  double environment = 0;          ///< change of stored energy by environment updates, at constant force (J)

  template <class Real>
  void add(const EnergyIncrements<Real>& e) noexcept {
    law += EnergyIncrements<double>{double(e.sliding),  double(e.rolling),  double(e.twisting),
                                    double(e.damping),  double(e.breakage), double(e.stiffness_change)};
  }
  /// Dissipated and released by the law (J).
  double dissipated() const noexcept { return law.dissipated(); }
  /// Stored energy that came without work: stiffness changes in the steps and environment updates (J).
  double unworked() const noexcept { return law.stiffness_change + environment; }
  /// boundary_work - (kinetic_change + stored_change + dissipated() - unworked() + host_dissipated) (J).
  double residual(double boundary_work, double kinetic_change, double stored_change,
                  double host_dissipated = 0) const noexcept {
    return boundary_work - (kinetic_change + stored_change + dissipated() - unworked() + host_dissipated);
  }
};

/// Sphere i against a plane through `point` with unit normal `plane_normal` pointing into the
/// half-space of the sphere; the plane moves at `plane_velocity` and does not turn. Pass
/// Model::plane_radius(radius) as radius_j to Model::step with this frame.
template <class Real>
THMC_HD inline ContactFrame<Real> plane_contact_frame(const Vec3<Real>& position, const Vec3<Real>& velocity,
                                                      const Vec3<Real>& angular_velocity, Real radius,
                                                      const Vec3<Real>& point, const Vec3<Real>& plane_normal,
                                                      const Vec3<Real>& plane_velocity) noexcept {
  ContactFrame<Real> f;
  f.normal = -plane_normal;  // from the sphere towards the plane
  f.distance = dot(position - point, plane_normal);
  f.gap = f.distance - radius;
  f.lever_i = radius + f.gap / 2;
  f.lever_j = Real(0);
  const Vec3<Real>& n = f.normal;
  const Vec3<Real> dv = velocity - plane_velocity;
  const Vec3<Real> v_rel = dv + cross(angular_velocity * f.lever_i, n);
  f.approach_rate = dot(dv, n);
  f.tangential_velocity = v_rel - n * dot(v_rel, n);
  f.twisting_rate = dot(angular_velocity, n);
  f.rolling_rate = angular_velocity - n * f.twisting_rate;
  f.mean_angular_velocity = angular_velocity * Real(0.5);
  f.mean_spin = f.twisting_rate / 2;
  return f;
}

namespace detail {
/// One real's range as an interval of the bits of |v| (IEEE 754 magnitudes order as their bits):
/// |v| is 0 or in [floor, limit] iff (bits - lo) <= span, unsigned, or bits == 0. NaN and inf
/// lie above every limit.
template <class Bits>
struct BitRange {
  std::size_t offset;
  Bits lo, span;
};

/// What validate_state checks of an Object, as flat lists of byte offsets (built once per type
/// from its description): a valid input then costs a few integer operations per real.
struct FieldChecks {
  std::vector<BitRange<std::uint64_t>> doubles;  ///< each double, each component of a vector
  std::vector<BitRange<std::uint32_t>> floats;   ///< the same for float
  std::vector<std::pair<std::size_t, int>> codes;         ///< one-byte codes: offset, count
  std::vector<std::pair<std::size_t, bool>> directions;   ///< offset of x, single precision
};

template <class Real, class Bits>
BitRange<Bits> bit_range(std::size_t offset, const UnitRange& r) noexcept {
  const Real limit = Real(r.limit) <= Real(r.limit) ? Real(r.limit) : std::numeric_limits<Real>::max();
  const Real floor = Real(r.floor);
  Bits lo, hi;
  std::memcpy(&lo, &floor, sizeof lo);
  std::memcpy(&hi, &limit, sizeof hi);
  return {offset, lo, Bits(hi - lo)};
}

template <class Object>
const FieldChecks& field_checks() {
  static const FieldChecks checks = [] {
    FieldChecks c;
    const Object o{};
    const char* base = reinterpret_cast<const char*>(&o);
    const auto add_real = [&c, base](const auto& x, const UnitRange& r) {
      using R = std::remove_cv_t<std::remove_reference_t<decltype(x)>>;
      const std::size_t at = std::size_t(reinterpret_cast<const char*>(&x) - base);
      if constexpr (sizeof(R) == sizeof(float))
        c.floats.push_back(bit_range<R, std::uint32_t>(at, r));
      else
        c.doubles.push_back(bit_range<R, std::uint64_t>(at, r));
    };
    for_each_field(o, [&](const FieldInfo& f, const auto& v) {
      using V = std::remove_cv_t<std::remove_reference_t<decltype(v)>>;
      const UnitRange r = unit_range(f.unit);
      if constexpr (std::is_floating_point_v<V>) {
        add_real(v, r);
      } else if constexpr (std::is_enum_v<V>) {
        static_assert(sizeof(V) == 1, "thmc: a state's codes are one byte (thmc::Code)");
        c.codes.push_back({std::size_t(reinterpret_cast<const char*>(&v) - base), f.codes});
      } else if constexpr (!std::is_integral_v<V>) {
        if (f.direction)
          c.directions.push_back({std::size_t(reinterpret_cast<const char*>(&v.x) - base), sizeof v.x == sizeof(float)});
        else
          add_real(v.x, r), add_real(v.y, r), add_real(v.z, r);
      }
    });
    return c;
  }();
  return checks;
}

template <class Bits>
inline bool bits_in_range(const char* base, const std::vector<BitRange<Bits>>& ranges) noexcept {
  constexpr Bits magnitude = Bits(~Bits(0)) >> 1;
  bool ok = true;
  for (const BitRange<Bits>& e : ranges) {
    Bits b;
    std::memcpy(&b, base + e.offset, sizeof b);
    b &= magnitude;
    ok &= (Bits(b - e.lo) <= e.span) | (b == 0);
  }
  return ok;
}

/// Whether |n|^2 is that of a unit vector, or of the zero vector of a direction not set yet.
inline bool direction_norm2_valid(double n2) noexcept {
  return std::isfinite(n2) && (n2 == 0 || std::fabs(n2 - 1) <= direction_tolerance);
}

template <class R>
inline double direction_norm2(const char* at) noexcept {
  R x[3];
  std::memcpy(x, at, sizeof x);
  return double(x[0]) * double(x[0]) + double(x[1]) * double(x[1]) + double(x[2]) * double(x[2]);
}

/// Whether every field of object passes validate_state's checks (fields_valid is the fast walk,
/// throw_for_invalid_field the one that names the first failure).
template <class Object>
bool fields_valid(const Object& object) noexcept {
  const FieldChecks& c = field_checks<Object>();
  const char* base = reinterpret_cast<const char*>(&object);
  bool ok = bits_in_range(base, c.doubles);
  ok &= bits_in_range(base, c.floats);
  for (const auto& [offset, codes] : c.codes) ok &= int(static_cast<unsigned char>(base[offset])) < codes;
  for (const auto& [offset, single] : c.directions) {
    const double n2 = single ? direction_norm2<float>(base + offset) : direction_norm2<double>(base + offset);
    ok &= direction_norm2_valid(n2);
  }
  return ok;
}

/// Finite and in r (NaN fails every comparison).
template <class Real>
THMC_INLINE bool real_in_range(Real v, const UnitRange& r) noexcept {
  return in_unit_range(std::fabs(double(v)), r);
}

/// Whether one described field passes validate_state's checks: reals finite and in their unit's
/// physical range (unit_ranges), a direction a unit vector or zero, codes in range.
template <class V>
THMC_INLINE bool field_is_valid(const FieldInfo& f, const UnitRange& r, const V& v) noexcept {
  if constexpr (std::is_floating_point_v<V>) {
    return real_in_range(v, r);
  } else if constexpr (std::is_enum_v<V>) {
    const long long code = static_cast<long long>(v);
    return code >= 0 && code < f.codes;
  } else if constexpr (std::is_integral_v<V>) {
    return true;
  } else if (f.direction) {
    return direction_norm2_valid(double(v.x) * double(v.x) + double(v.y) * double(v.y) + double(v.z) * double(v.z));
  } else {
    return real_in_range(v.x, r) && real_in_range(v.y, r) && real_in_range(v.z, r);
  }
}

/// Throws for a real of field `name` outside r.
template <class Real>
void require_in_unit_range(const char* name, Real v, const UnitRange& r) {
  require_finite(name, v, r.unit);
  if (!real_in_range(v, r)) throw_invalid(name, v, r.unit, unit_range_requirement(r));
}

/// Throws for the first field of `object` that fails field_is_valid, naming it "<prefix><field>"
/// (a vector's component as "<prefix><field>.x").
template <class Object>
void throw_for_invalid_field(const Object& object, const char* prefix) {
  for_each_field(object, [prefix](const FieldInfo& f, const auto& v) {
    using V = std::remove_cv_t<std::remove_reference_t<decltype(v)>>;
    const UnitRange r = unit_range(f.unit);
    if (field_is_valid(f, r, v)) return;
    const std::string name = std::string(prefix) + f.name;
    if constexpr (std::is_floating_point_v<V>) {
      require_in_unit_range(name.c_str(), v, r);
    } else if constexpr (std::is_enum_v<V>) {
      const long long code = static_cast<long long>(v);
      throw_invalid(name.c_str(), code, "", "must be a code from 0 to " + std::to_string(f.codes - 1));
    } else if constexpr (!std::is_integral_v<V>) {
      if (f.direction) {
        require_finite((name + ".x").c_str(), v.x, "");
        require_finite((name + ".y").c_str(), v.y, "");
        require_finite((name + ".z").c_str(), v.z, "");
        const double n2 = double(v.x) * double(v.x) + double(v.y) * double(v.y) + double(v.z) * double(v.z);
        throw_invalid((name + " |n|").c_str(), std::sqrt(n2), "",
                      "must be a unit vector, or zero where there is none yet, to " +
                          shortest_decimal(direction_tolerance) + " in |n|^2");
      }
      require_in_unit_range((name + ".x").c_str(), v.x, r);
      require_in_unit_range((name + ".y").c_str(), v.y, r);
      require_in_unit_range((name + ".z").c_str(), v.z, r);
    }
  });
}

/// Every field of a described struct valid: one walk over flat offsets without building names,
/// so a valid input costs a few comparisons per real; the names are built only to report a failure.
template <class Object>
void require_valid_fields(const Object& object, const char* prefix) {
  if (!fields_valid(object)) throw_for_invalid_field(object, prefix);
}
}  // namespace detail

/// Checks a state read from outside (a file, Python, another process): every real field finite
/// and in its unit's physical range (unit_ranges), the normal a unit vector or zero, every code
/// in range. Throws thmc::invalid_argument naming "state.<field>".
template <class State>
void validate_state(const State& s) {
  detail::require_valid_fields(s, "state.");
}

/// Checks kinematics: every field finite and in its unit's physical range, radii > 0, centres
/// distinct. Throws naming "kinematics.<field>".
template <class Real>
void validate(const PairKinematics<Real>& k) {
  detail::require_positive("kinematics.radius_i", k.radius_i, "m");
  detail::require_positive("kinematics.radius_j", k.radius_j, "m");
  detail::require_valid_fields(k, "kinematics.");
  const Real distance = norm(k.position_j - k.position_i);
  if (!(distance > Real(0)))
    detail::throw_invalid("centre distance |position_j - position_i|", distance, "m", "must be > 0");
}

/// A host's time step: finite, >= 0 and in the physical range of "s" (unit_ranges) ("dt", s).
template <class Real>
void validate_time_step(Real dt) {
  detail::require_non_negative("dt", dt, "s");
  detail::require_in_unit_range("dt", dt, unit_range("s"));
}

/// Model::step with every input checked first (parameters, state, kinematics, dt >= 0 finite):
/// for hosts that take input from outside. Kernels in a host's loop call Model::step directly.
/// Inputs that pass their checks can still lie beyond the range where the step is representable
/// (a stored force of 1e300 N, a stiffness ratio of 1e-310): then the forces or the new state are
/// not finite, and checked_step throws instead of returning them.
/// With the pair's masses (kg, > 0; mass_j = +inf for a plane), which a law with damping needs.
template <class Model, class Real>
typename Model::StepResult checked_step(const typename Model::Parameters& params, const typename Model::State& old,
                                        const PairKinematics<Real>& kin, const PairMass<Real>& mass, Real dt,
                                        std::int64_t step_index) {
  validate(params);
  validate_state(old);
  validate(kin);
  validate_time_step(dt);
  if constexpr (Model::has_damping) {
    detail::require_positive("mass.mass_i", mass.mass_i, "kg");
    if (!(mass.mass_j > Real(0))) detail::throw_invalid("mass.mass_j", mass.mass_j, "kg", "must be > 0 (+inf for a plane)");
  }
  const typename Model::StepResult r = Model::step(params, old, kin, mass, dt, step_index);
  bool finite = true;
  Real bad = Real(0);
  auto check = [&finite, &bad](Real x) {
    if (finite && !std::isfinite(x)) finite = false, bad = x;
  };
  for (const Vec3<Real>* v : {&r.forces.force_i, &r.forces.bond_force_i, &r.forces.torque_i, &r.forces.torque_j}) {
    check(v->x);
    check(v->y);
    check(v->z);
  }
  for_each_field(r.state, [&check](const FieldInfo&, const auto& v) {
    using V = std::remove_cv_t<std::remove_reference_t<decltype(v)>>;
    if constexpr (std::is_floating_point_v<V>) {
      check(v);
    } else if constexpr (!std::is_enum_v<V> && !std::is_integral_v<V>) {
      check(v.x);
      check(v.y);
      check(v.z);
    }
  });
  if (!finite)
    detail::throw_invalid("result of checked_step", bad, "",
                          "must be finite: the parameters, state, kinematics or dt lie beyond the range where the "
                          "step is representable");
  return r;
}
template <class Model, class Real>
typename Model::StepResult checked_step(const typename Model::Parameters& params, const typename Model::State& old,
                                        const PairKinematics<Real>& kin, Real dt, std::int64_t step_index) {
  static_assert(!Model::has_damping, "thmc::checked_step: a law with damping needs the masses: checked_step(params, "
                                     "state, kinematics, PairMass{m_i, m_j}, dt, step_index)");
  return checked_step<Model>(params, old, kin, PairMass<Real>{Real(1), Real(1)}, dt, step_index);
}

/// Model::create_bond with its inputs checked (for input from outside): the state
/// (validate_state), every bond property finite and >= 0 ("properties.<field>"), E_b
/// ("youngs_modulus", > 0 with environment updates, which divide by it, >= 0 otherwise).
template <class Model>
typename Model::State checked_create_bond(const typename Model::State& state,
                                          const typename Model::bond_part::Properties& properties,
                                          typename Model::real_type youngs_modulus) {
  static_assert(Model::has_bond, "thmc::checked_create_bond needs feature::bond");
  validate_state(state);
  const auto& p = properties;
  detail::require_non_negative("properties.normal_stiffness", p.normal_stiffness, "N/m");
  detail::require_non_negative("properties.rolling_stiffness", p.rolling_stiffness, "N m/rad");
  detail::require_non_negative("properties.tensile_resistance", p.tensile_resistance, "N");
  detail::require_non_negative("properties.compressive_resistance", p.compressive_resistance, "N");
  detail::require_non_negative("properties.bond_radius", p.bond_radius, "m");
  if constexpr (Model::has_environment_updates)
    detail::require_positive("youngs_modulus", youngs_modulus, "Pa");
  else
    detail::require_non_negative("youngs_modulus", youngs_modulus, "Pa");
  return Model::create_bond(state, properties, youngs_modulus);
}

/// Model::update_environment with its inputs checked: the state, E_b > 0 and the strengths >= 0
/// ("hydrate.<field>").
template <class Model>
typename Model::State checked_update_environment(const typename Model::State& state,
                                                 const typename Model::bond_part::Environment& hydrate) {
  static_assert(Model::has_environment_updates, "thmc::checked_update_environment needs feature::environment_updates");
  validate_state(state);
  detail::require_positive("hydrate.youngs_modulus", hydrate.youngs_modulus, "Pa");
  detail::require_non_negative("hydrate.compressive_strength", hydrate.compressive_strength, "Pa");
  detail::require_non_negative("hydrate.tensile_strength", hydrate.tensile_strength, "Pa");
  return Model::update_environment(state, hydrate);
}

/// Model::stiffness with its inputs checked: the state, radii > 0 and a finite gap (the
/// parameters are validated once, by validate(params), as for every entry).
template <class Model>
ContactStiffness<typename Model::real_type> checked_stiffness(const typename Model::Parameters& params,
                                                              const typename Model::State& state,
                                                              typename Model::real_type radius_i,
                                                              typename Model::real_type radius_j,
                                                              typename Model::real_type gap) {
  validate_state(state);
  detail::require_positive("radius_i", radius_i, "m");
  detail::require_positive("radius_j", radius_j, "m");
  detail::require_finite("gap", gap, "m");
  return Model::stiffness(params, state, radius_i, radius_j, gap);
}

/// pair_critical_time_step with its inputs checked: stiffnesses >= 0 ("stiffness.<field>"), masses
/// and moments of inertia > 0, levers >= 0 ("mass_i", "inertia_i", "lever_i", and _j).
template <class Real>
Real checked_pair_critical_time_step(const ContactStiffness<Real>& k, const BodyInertia<Real>& i,
                                     const BodyInertia<Real>& j) {
  detail::require_non_negative("stiffness.normal", k.normal, "N/m");
  detail::require_non_negative("stiffness.shear", k.shear, "N/m");
  detail::require_non_negative("stiffness.rolling", k.rolling, "N m/rad");
  detail::require_non_negative("stiffness.twisting", k.twisting, "N m/rad");
  detail::require_positive("mass_i", i.mass, "kg");
  detail::require_positive("inertia_i", i.inertia, "kg m^2");
  detail::require_non_negative("lever_i", i.lever, "m");
  detail::require_positive("mass_j", j.mass, "kg");
  detail::require_positive("inertia_j", j.inertia, "kg m^2");
  detail::require_non_negative("lever_j", j.lever, "m");
  return pair_critical_time_step(k, i, j);
}

}  // namespace thmc
