// thmc: the bond failure envelope (paper eqs. 5-9, docs/physics.md section 5).
//
// Normal bond force F_n positive in compression. With the tensile and compressive resistances
// R_nt, R_nc (eq. 6) the envelope size of eqs. 7-9 is
//   S = (R_nt + R_nc)^2 - (2 F_n - R_nc + R_nt)^2 = 4 (R_nt + F_n)(R_nc - F_n),
// evaluated in the factored form (no cancellation near the tips F_n = -R_nt and F_n = R_nc).
// Eq. 5 is evaluated multiplied through by R_b^2 S, so nothing is divided by a resistance that can
// vanish. (Calls inside thmc::unchecked are qualified: ADL on BondResistances would otherwise also
// find the checked overloads in thmc.) Conventions at the edges:
//   - at or beyond a tip (S <= 0) the bond is broken whatever the other loads (pure tension or
//     compression failure); eq. 5's "critical" (= 1) counts as broken;
//   - a bond with a zero resistance (S = 0 or R_b = 0) is broken by any load, zero load included;
//   - the utilisation is never NaN: +infinity wherever the envelope has collapsed.
#pragma once

#include <cmath>

#include "thmc/config.hpp"
#include "thmc/enums.hpp"
#include "thmc/error.hpp"
#include "thmc/math/lane.hpp"

namespace thmc {

/// Side of the envelope a bond sits on: compression when 2 F_n > R_nc - R_nt (right of the
/// ellipse centre), tension otherwise (the centre itself counts as tension).
enum class FailureSide : Code { tension, compression };

/// The term of eq. 5 that dominates: normal when the normal force alone is at or beyond a tip
/// (S <= 0) or no shear / moment term contributes.
enum class FailureTerm : Code { normal, shear, rolling, twisting };

template <>
struct EnumTable<FailureSide> {
  static constexpr const char* name = "FailureSide";
  static constexpr const char* doc = "Side of the bond envelope (eq. 5): compression when 2 F_n > R_nc - R_nt, tension otherwise.";
  static constexpr std::array<EnumName<FailureSide>, 2> values{{{"tension", FailureSide::tension}, {"compression", FailureSide::compression}}};
};

template <>
struct EnumTable<FailureTerm> {
  static constexpr const char* name = "FailureTerm";
  static constexpr const char* doc = "Dominant term of eq. 5: normal (at or beyond a tip, or no shear/moment load), shear, rolling or twisting.";
  static constexpr std::array<EnumName<FailureTerm>, 4> values{{{"normal", FailureTerm::normal}, {"shear", FailureTerm::shear}, {"rolling", FailureTerm::rolling}, {"twisting", FailureTerm::twisting}}};
};

/// Normal resistances and radius of one bond (eq. 6).
template <class Real>
struct BondResistances {
  Real tensile;      ///< R_nt = sigma_t A_b (N)
  Real compressive;  ///< R_nc = sigma_c A_b (N)
  Real bond_radius;  ///< R_b (m)
};

/// Outcome of eq. 5 for one bond.
template <class Real>
struct EnvelopeResult {
  Real utilisation;      ///< LHS of eq. 5 (-): sum of squared load / resistance ratios; +inf if collapsed
  bool broken;           ///< utilisation >= 1
  FailureSide side;      ///< side of the ellipse centre at the current F_n
  FailureTerm dominant;  ///< largest term of eq. 5 (normal when S <= 0 or no shear / moment load)
};

namespace unchecked {

/// R_nt = sigma_t A_b, R_nc = sigma_c A_b with A_b = pi R_b^2 (eqs. 6a,b).
template <class Real>
THMC_HD BondResistances<Real> bond_resistances(const Real& tensile_strength, const Real& compressive_strength,
                                               const Real& bond_radius) noexcept {
  const Real area = Real(lane::scalar_t<Real>(3.14159265358979323846264338327950288L)) * bond_radius * bond_radius;
  return {tensile_strength * area, compressive_strength * area, bond_radius};
}

/// S of eqs. 7-9 (N^2), factored: 4 (R_nt + F_n)(R_nc - F_n). Negative beyond the tips.
/// (Real: one bond, or a SIMD pack of W, thmc/math/lane.hpp; so for eq. 5 below.)
template <class Real>
THMC_HD Real envelope_discriminant(const Real& normal_force, const BondResistances<Real>& r) noexcept {
  return Real(4) * (r.tensile + normal_force) * (r.compressive - normal_force);
}

}  // namespace unchecked

namespace detail {
template <class Real>
THMC_HD Real envelope_root(Real normal_force, const BondResistances<Real>& r) noexcept {
  const Real s = unchecked::envelope_discriminant(normal_force, r);
  return s > Real(0) ? std::sqrt(s) : Real(0);
}
// The three terms of eq. 5 and the capacity they are compared with, all multiplied by R_b^2 S (N^2 m^2).
template <class Real>
struct EnvelopeTerms {
  Real shear, rolling, twisting, capacity;
};
template <class L>
THMC_HD inline EnvelopeTerms<L> envelope_terms(const L& normal_force, const L& shear_force_squared,
                                        const L& rolling_moment_squared, const L& twisting_moment_squared,
                                        const BondResistances<L>& r) noexcept {
  using Real = lane::scalar_t<L>;
  // 1/0.145^2, 1/0.175^2, 1/0.189^2 (eqs. 7-9).
  constexpr Real shear_weight = Real(1) / (Real(0.145) * Real(0.145));
  constexpr Real rolling_weight = Real(1) / (Real(0.175) * Real(0.175));
  constexpr Real twisting_weight = Real(1) / (Real(0.189) * Real(0.189));
  const L rb2 = r.bond_radius * r.bond_radius;
  return {L(shear_weight) * rb2 * shear_force_squared, L(rolling_weight) * rolling_moment_squared,
          L(twisting_weight) * twisting_moment_squared, rb2 * unchecked::envelope_discriminant(normal_force, r)};
}
}  // namespace detail

namespace unchecked {

/// R_s,b = 0.145 sqrt(S) (N), eq. 7; 0 at and beyond the tips.
template <class Real>
THMC_HD Real shear_resistance(Real normal_force, const BondResistances<Real>& r) noexcept {
  return Real(0.145) * detail::envelope_root(normal_force, r);
}

/// R_r,b = 0.175 R_b sqrt(S) (N m), eq. 8; 0 at and beyond the tips.
template <class Real>
THMC_HD Real rolling_resistance(Real normal_force, const BondResistances<Real>& r) noexcept {
  return Real(0.175) * r.bond_radius * detail::envelope_root(normal_force, r);
}

/// R_t,b = 0.189 R_b sqrt(S) (N m), eq. 9; 0 at and beyond the tips.
template <class Real>
THMC_HD Real twisting_resistance(Real normal_force, const BondResistances<Real>& r) noexcept {
  return Real(0.189) * r.bond_radius * detail::envelope_root(normal_force, r);
}

/// Eq. 5 on squared magnitudes (N^2, N^2 m^2, N^2 m^2): broken when
/// R_b^2 F_s^2 / 0.145^2 + M_r^2 / 0.175^2 + M_t^2 / 0.189^2 >= R_b^2 S. No sqrt, no division.
/// A NaN load counts as broken.
template <class L>
THMC_HD inline lane::mask_t<L> is_broken_squared(const L& normal_force, const L& shear_force_squared,
                                          const L& rolling_moment_squared, const L& twisting_moment_squared,
                                          const BondResistances<L>& r) noexcept {
  const detail::EnvelopeTerms<L> t = detail::envelope_terms(
      normal_force, shear_force_squared, rolling_moment_squared, twisting_moment_squared, r);
  return !(t.shear + t.rolling + t.twisting < t.capacity);
}

/// Eq. 5 on magnitudes (N, N m, N m); see is_broken_squared.
template <class Real>
THMC_HD bool is_broken(Real normal_force, Real shear_force_magnitude, Real rolling_moment_magnitude,
                       Real twisting_moment_magnitude, const BondResistances<Real>& r) noexcept {
  return unchecked::is_broken_squared(normal_force, shear_force_magnitude * shear_force_magnitude,
                           rolling_moment_magnitude * rolling_moment_magnitude,
                           twisting_moment_magnitude * twisting_moment_magnitude, r);
}

/// Eq. 5 with utilisation, side and dominant term, on squared magnitudes (N^2, N^2 m^2, N^2 m^2).
/// broken agrees with is_broken_squared, and broken == (utilisation >= 1).
template <class Real>
THMC_HD EnvelopeResult<Real> envelope_check_squared(Real normal_force, Real shear_force_squared,
                                                    Real rolling_moment_squared, Real twisting_moment_squared,
                                                    const BondResistances<Real>& r) noexcept {
  const detail::EnvelopeTerms<Real> t = detail::envelope_terms(
      normal_force, shear_force_squared, rolling_moment_squared, twisting_moment_squared, r);
  const Real load = t.shear + t.rolling + t.twisting;
  EnvelopeResult<Real> e{};
  e.broken = !(load < t.capacity);
  const Real inf = Real(HUGE_VAL);  // +infinity (HUGE_VAL: usable in device code too)
  e.utilisation = t.capacity > Real(0) ? load / t.capacity : inf;
  if (!(e.utilisation == e.utilisation)) e.utilisation = inf;  // NaN load or inf / inf
  e.side = Real(2) * normal_force > r.compressive - r.tensile ? FailureSide::compression : FailureSide::tension;
  if (!(unchecked::envelope_discriminant(normal_force, r) > Real(0)) || !(load > Real(0))) {
    e.dominant = FailureTerm::normal;
  } else if (t.shear >= t.rolling && t.shear >= t.twisting) {
    e.dominant = FailureTerm::shear;
  } else {
    e.dominant = t.rolling >= t.twisting ? FailureTerm::rolling : FailureTerm::twisting;
  }
  return e;
}

/// Eq. 5 on magnitudes (N, N m, N m); see envelope_check_squared.
template <class Real>
THMC_HD EnvelopeResult<Real> envelope_check(Real normal_force, Real shear_force_magnitude,
                                            Real rolling_moment_magnitude, Real twisting_moment_magnitude,
                                            const BondResistances<Real>& r) noexcept {
  return unchecked::envelope_check_squared(normal_force, shear_force_magnitude * shear_force_magnitude,
                                rolling_moment_magnitude * rolling_moment_magnitude,
                                twisting_moment_magnitude * twisting_moment_magnitude, r);
}

}  // namespace unchecked

/// The loads a bond failure criterion judges (Real: one bond; a SIMD pack: W): F_n (N,
/// compression > 0) and the squared magnitudes of the shear force (N^2) and of the rolling and
/// twisting moments (N^2 m^2).
template <class L>
struct BondLoads {
  L normal_force, shear_squared, rolling_squared, twisting_squared;
};

/// How a bond failed: a side and a term, each an enum with an EnumTable (thmc/enums.hpp). A
/// criterion's modes are all side x term pairs: the hosts' breakage tallies, their names and the
/// state's codes are generated from the two tables (thmc::BreakageCountsOf, the LAMMPS slots, the
/// Python enums).
template <class Side, class Term>
struct FailureMode {
  Side side;
  Term term;
};

/// The hydrate bond's failure criterion: eq. 5, the elliptic envelope (the default policy of
/// thmc::HydrateBond). A criterion provides `Side`, `Term`, broken(loads, resistances) over lanes
/// (no sqrt, no division here) and mode(loads, resistances) for one bond that broke.
struct EllipticEnvelope {
  using Side = FailureSide;
  using Term = FailureTerm;
  template <class L>
  THMC_HD static lane::mask_t<L> broken(const BondLoads<L>& f, const BondResistances<L>& r) noexcept {
    return unchecked::is_broken_squared(f.normal_force, f.shear_squared, f.rolling_squared, f.twisting_squared, r);
  }
  template <class Real>
  THMC_HD static FailureMode<Side, Term> mode(const BondLoads<Real>& f, const BondResistances<Real>& r) noexcept {
    const EnvelopeResult<Real> e = unchecked::envelope_check_squared(f.normal_force, f.shear_squared,
                                                                     f.rolling_squared, f.twisting_squared, r);
    return {e.side, e.dominant};
  }
};

namespace detail {
template <class Real>
void require_valid_resistances(const BondResistances<Real>& r) {
  require_non_negative("resistances.tensile", r.tensile, "N");
  require_non_negative("resistances.compressive", r.compressive, "N");
  require_non_negative("resistances.bond_radius", r.bond_radius, "m");
}
template <class Real>
void require_valid_loads(Real normal_force, Real shear_force, Real rolling_moment, Real twisting_moment,
                         const char* shear_name, const char* rolling_name, const char* twisting_name,
                         const char* shear_unit, const char* moment_unit) {
  require_finite("normal_bond_force", normal_force, "N");
  require_non_negative(shear_name, shear_force, shear_unit);
  require_non_negative(rolling_name, rolling_moment, moment_unit);
  require_non_negative(twisting_name, twisting_moment, moment_unit);
}
}  // namespace detail

/// Checked eqs. 6a,b: strengths (Pa) and bond radius (m) finite and >= 0.
template <class Real>
BondResistances<Real> bond_resistances(Real tensile_strength, Real compressive_strength, Real bond_radius) {
  detail::require_non_negative("tensile_strength", tensile_strength, "Pa");
  detail::require_non_negative("compressive_strength", compressive_strength, "Pa");
  detail::require_non_negative("bond_radius", bond_radius, "m");
  const BondResistances<Real> r = unchecked::bond_resistances(tensile_strength, compressive_strength, bond_radius);
  detail::require_finite_result("bond_resistances (tensile)", r.tensile);
  detail::require_finite_result("bond_resistances (compressive)", r.compressive);
  return r;
}

/// Checked S of eqs. 7-9 (N^2).
template <class Real>
Real envelope_discriminant(Real normal_force, const BondResistances<Real>& r) {
  detail::require_finite("normal_bond_force", normal_force, "N");
  detail::require_valid_resistances(r);
  return detail::finite_result("envelope_discriminant", unchecked::envelope_discriminant(normal_force, r));
}

/// Checked eq. 7 (N).
template <class Real>
Real shear_resistance(Real normal_force, const BondResistances<Real>& r) {
  detail::require_finite("normal_bond_force", normal_force, "N");
  detail::require_valid_resistances(r);
  return detail::finite_result("shear_resistance", unchecked::shear_resistance(normal_force, r));
}

/// Checked eq. 8 (N m).
template <class Real>
Real rolling_resistance(Real normal_force, const BondResistances<Real>& r) {
  detail::require_finite("normal_bond_force", normal_force, "N");
  detail::require_valid_resistances(r);
  return detail::finite_result("rolling_resistance", unchecked::rolling_resistance(normal_force, r));
}

/// Checked eq. 9 (N m).
template <class Real>
Real twisting_resistance(Real normal_force, const BondResistances<Real>& r) {
  detail::require_finite("normal_bond_force", normal_force, "N");
  detail::require_valid_resistances(r);
  return detail::finite_result("twisting_resistance", unchecked::twisting_resistance(normal_force, r));
}

/// Checked eq. 5 on magnitudes (N, N m, N m).
template <class Real>
bool is_broken(Real normal_force, Real shear_force_magnitude, Real rolling_moment_magnitude,
               Real twisting_moment_magnitude, const BondResistances<Real>& r) {
  detail::require_valid_loads(normal_force, shear_force_magnitude, rolling_moment_magnitude,
                              twisting_moment_magnitude, "shear_force_magnitude", "rolling_moment_magnitude",
                              "twisting_moment_magnitude", "N", "N m");
  detail::require_valid_resistances(r);
  return unchecked::is_broken(normal_force, shear_force_magnitude, rolling_moment_magnitude,
                              twisting_moment_magnitude, r);
}

/// Checked eq. 5 on squared magnitudes (N^2, N^2 m^2, N^2 m^2).
template <class Real>
bool is_broken_squared(Real normal_force, Real shear_force_squared, Real rolling_moment_squared,
                       Real twisting_moment_squared, const BondResistances<Real>& r) {
  detail::require_valid_loads(normal_force, shear_force_squared, rolling_moment_squared, twisting_moment_squared,
                              "shear_force_squared", "rolling_moment_squared", "twisting_moment_squared",
                              "N^2", "N^2 m^2");
  detail::require_valid_resistances(r);
  return unchecked::is_broken_squared(normal_force, shear_force_squared, rolling_moment_squared,
                                      twisting_moment_squared, r);
}

/// Checked eq. 5 with utilisation, side and dominant term, on magnitudes (N, N m, N m).
template <class Real>
EnvelopeResult<Real> envelope_check(Real normal_force, Real shear_force_magnitude, Real rolling_moment_magnitude,
                                    Real twisting_moment_magnitude, const BondResistances<Real>& r) {
  detail::require_valid_loads(normal_force, shear_force_magnitude, rolling_moment_magnitude,
                              twisting_moment_magnitude, "shear_force_magnitude", "rolling_moment_magnitude",
                              "twisting_moment_magnitude", "N", "N m");
  detail::require_valid_resistances(r);
  return unchecked::envelope_check(normal_force, shear_force_magnitude, rolling_moment_magnitude,
                                   twisting_moment_magnitude, r);
}

/// Checked eq. 5 with utilisation, side and dominant term, on squared magnitudes.
template <class Real>
EnvelopeResult<Real> envelope_check_squared(Real normal_force, Real shear_force_squared,
                                            Real rolling_moment_squared, Real twisting_moment_squared,
                                            const BondResistances<Real>& r) {
  detail::require_valid_loads(normal_force, shear_force_squared, rolling_moment_squared, twisting_moment_squared,
                              "shear_force_squared", "rolling_moment_squared", "twisting_moment_squared",
                              "N^2", "N^2 m^2");
  detail::require_valid_resistances(r);
  return unchecked::envelope_check_squared(normal_force, shear_force_squared, rolling_moment_squared,
                                           twisting_moment_squared, r);
}

}  // namespace thmc
