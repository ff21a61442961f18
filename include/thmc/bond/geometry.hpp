// thmc: geometry of one cementation bond, its hydrate volume and the bond-creation rule
// (paper eqs. 10-13, docs/physics.md section 3).
//
// A pair: radii r1, r2 (m), surface gap g = d - r1 - r2 (m, < 0 when the particles overlap),
// radius multiplier lambda in (0, 1]. The bond is the cylinder of radius R_b = lambda min(r1, r2)
// around the line of centres; its hydrate fills the part of that cylinder that lies between the
// two centres and outside both spheres.
#pragma once

#include <cmath>
#include <sstream>

#include "thmc/config.hpp"
#include "thmc/error.hpp"

namespace thmc {

/// Derived geometry of one bond (all lengths in m).
template <class Real>
struct BondGeometry {
  Real bond_radius;          ///< R_b = lambda min(r1, r2) (m)
  Real bond_width;           ///< w_MH = 2 R_b (m)
  Real cap_height_1;         ///< h1: cap of particle 1 inside the bond cylinder (m), eq. 11a
  Real cap_height_2;         ///< h2: cap of particle 2 inside the bond cylinder (m), eq. 11b
  Real lens_cap_height_1;    ///< h4: particle 1's cap of the overlap lens (m), eq. 13b; 0 when g >= 0
  Real lens_cap_height_2;    ///< h3: particle 2's cap of the overlap lens (m), eq. 13a; 0 when g >= 0
  Real centre_distance;      ///< d = r1 + r2 + g (m)
  Real rim_height;           ///< g + h1 + h2: bond height at its rim (m); <= 0: lens wider than bond
  Real equivalent_diameter;  ///< D_b = 4 r1 r2 / (r1 + r2) (m), 2 r for equal spheres
  Real slenderness;          ///< m = g / w_MH (-)
  Real diameter_ratio;       ///< n = D_b / w_MH (-), >= 1 / lambda >= 1
};

namespace unchecked {

/// R_b = lambda min(r1, r2), the bond cylinder radius (m) (section 2.3, docs/physics.md section 3).
template <class Real>
THMC_HD inline Real bond_radius(Real r1, Real r2, Real lambda) noexcept {
  return lambda * (r1 < r2 ? r1 : r2);
}

/// w_MH = 2 R_b, the bond width (m).
template <class Real>
THMC_HD inline Real bond_width(Real r1, Real r2, Real lambda) noexcept {
  return Real(2) * bond_radius(r1, r2, lambda);
}

/// h = r - sqrt(r^2 - R_b^2) (m), eq. 11a,b, in the cancellation-free form R_b^2 / (r + sqrt(r^2 - R_b^2)).
template <class Real>
THMC_HD inline Real cap_height(Real r, Real bond_radius) noexcept {
  THMC_ASSERT(bond_radius >= Real(0) && bond_radius <= r);
  return bond_radius * bond_radius / (r + std::sqrt((r - bond_radius) * (r + bond_radius)));
}

/// Cap height (m) of particle `r_own` inside the overlap lens with particle `r_other`, eq. 13a,b with
/// the centre distance d = r1 + r2 + g (corrected eq. 13c): (-g)(2 r_other + g) / (2 d); 0 for g >= 0.
/// The two lens caps add up to -g.
template <class Real>
THMC_HD inline Real lens_cap_height(Real r_own, Real r_other, Real gap) noexcept {
  if (!(gap < Real(0))) return Real(0);
  const Real overlap = -gap;
  return overlap * (Real(2) * r_other - overlap) / (Real(2) * (r_own + r_other + gap));
}

/// D_b = 4 r1 r2 / (r1 + r2) (m): the particle diameter that the equal-sphere stiffness formulas use
/// for unequal radii (twice the harmonic common radius R; 2 r for equal spheres; D_b >= 2 min(r1, r2),
/// so n >= 1 / lambda). docs/physics.md section 4: within +4% (K_n) / +8% (K_r) of the exact integrals up
/// to r2/r1 = 5, where D_b = 2 min(r) would be -31% / -39%.
template <class Real>
THMC_HD inline Real equivalent_diameter(Real r1, Real r2) noexcept {
  return Real(4) * r1 * r2 / (r1 + r2);
}

/// m = g / w_MH, the bond slenderness (-) (docs/physics.md section 3).
template <class Real>
THMC_HD inline Real slenderness(Real gap, Real bond_width) noexcept {
  return gap / bond_width;
}

/// n = D_b / w_MH (-) (docs/physics.md section 3).
template <class Real>
THMC_HD inline Real diameter_ratio(Real equivalent_diameter, Real bond_width) noexcept {
  return equivalent_diameter / bond_width;
}

template <class Real>
THMC_HD inline BondGeometry<Real> bond_geometry(Real r1, Real r2, Real gap, Real lambda) noexcept {
  BondGeometry<Real> b{};
  b.bond_radius = bond_radius(r1, r2, lambda);
  b.bond_width = bond_width(r1, r2, lambda);
  b.cap_height_1 = cap_height(r1, b.bond_radius);
  b.cap_height_2 = cap_height(r2, b.bond_radius);
  b.lens_cap_height_1 = lens_cap_height(r1, r2, gap);
  b.lens_cap_height_2 = lens_cap_height(r2, r1, gap);
  b.centre_distance = r1 + r2 + gap;
  b.rim_height = gap + b.cap_height_1 + b.cap_height_2;
  b.equivalent_diameter = equivalent_diameter(r1, r2);
  b.slenderness = slenderness(gap, b.bond_width);
  b.diameter_ratio = diameter_ratio(b.equivalent_diameter, b.bond_width);
  return b;
}

/// Hydrate volume of one bond (m^3): eq. 10 (g >= 0) and eq. 12 with the corrected eq. 13c (g < 0);
/// exactly 0 once the overlap lens is at least as wide as the bond (g <= -(h1 + h2)).
///
/// Evaluated without cancellation. With u = rho^2 the volume is pi * integral of the axial gap
/// height h(u) = g + sum_i (r_i - s_i(u)), s_i(u) = sqrt(r_i^2 - u), from u0 to U = R_b^2, where
/// u0 = 0 for g >= 0 and u0 = (lens radius)^2 (h(u0) = 0) for g < 0. Integrating exactly,
///   V = pi (U - u0) [ h(u0) + (U - u0)/3 * sum_i (s_i0 + 2 s_i1) / (s_i0 + s_i1)^2 ],
/// s_i0 = s_i(u0), s_i1 = s_i(U). For g >= 0 this is eq. 10 term by term
/// (pi R_b^2 h_i - pi h_i^2 (r_i - h_i/3) = pi h_i^2 (r_i - 2 h_i/3)); for g < 0 it is eq. 12, with
/// s_10 = r1 - h4, s_20 = r2 - h3 and U - u0 = (g + h1 + h2) / sum_i 1/(s_i0 + s_i1), which stays
/// accurate as the lens approaches the bond width (V ~ pi (g + h1 + h2)^2 / sum_i 1/s_i1 there).
template <class Real>
THMC_HD inline Real hydrate_volume(Real r1, Real r2, Real gap, Real lambda) noexcept {
  const Real pi = Real(3.141592653589793238462643383279502884L);
  const Real rb = bond_radius(r1, r2, lambda);
  const Real s11 = std::sqrt((r1 - rb) * (r1 + rb));
  const Real s21 = std::sqrt((r2 - rb) * (r2 + rb));
  const Real rim = gap + cap_height(r1, rb) + cap_height(r2, rb);
  if (!(rim > Real(0))) return Real(0);
  Real s10 = r1, s20 = r2, du = rb * rb, base = gap;
  if (gap < Real(0)) {
    s10 = r1 - lens_cap_height(r1, r2, gap);
    s20 = r2 - lens_cap_height(r2, r1, gap);
    if (!(s10 + s11 > Real(0)) || !(s20 + s21 > Real(0))) return Real(0);
    du = rim / (Real(1) / (s10 + s11) + Real(1) / (s20 + s21));
    base = Real(0);
  }
  const Real shape = (s10 + Real(2) * s11) / ((s10 + s11) * (s10 + s11)) +
                     (s20 + Real(2) * s21) / ((s20 + s21) * (s20 + s21));
  return pi * du * (base + du / Real(3) * shape);
}

/// The volume a Weibull size effect (eq. 24) takes for a bond [m^3]: its hydrate volume, but at
/// least 1 % of the volume the same pair holds at g = 0 (docs/physics.md section 8). A pair
/// overlapping wider than its bond holds no hydrate (hydrate_volume = 0), and (v_ref/v)^(1/m_w)
/// would be infinite.
template <class Real>
THMC_HD inline Real size_effect_volume(Real r1, Real r2, Real gap, Real lambda) noexcept {
  const Real v = hydrate_volume(r1, r2, gap, lambda), touching = hydrate_volume(r1, r2, Real(0), lambda);
  return v > Real(0.01) * touching ? v : Real(0.01) * touching;
}

/// Bond creation at hydrate formation (docs/physics.md section 3; the paper leaves it undefined):
/// a bond forms when g <= m_cri w_MH (m_cri, critical slenderness, -). Overlapping pairs always
/// bond, also when the overlap lens is wider than the bond cylinder: such a bond holds no hydrate
/// volume (hydrate_volume = 0) but is a bond like any other.
template <class Real>
THMC_HD inline bool forms_bond(Real r1, Real r2, Real gap, Real lambda, Real critical_slenderness) noexcept {
  return gap <= critical_slenderness * bond_width(r1, r2, lambda);
}

}  // namespace unchecked

// ---- checked host entry points: validate, then call the unchecked kernel ----

namespace detail {

template <class Real>
void require_radius_multiplier(Real lambda) {
  require_in_range("lambda", lambda, Real(0), Real(1), "", /*lo_open=*/true);
}

/// r1, r2 > 0 and a finite gap with a positive centre distance (gap > -(r1 + r2)).
template <class Real>
void require_particle_pair(const char* r1_name, Real r1, const char* r2_name, Real r2, const char* gap_name, Real gap) {
  require_positive(r1_name, r1, "m");
  require_positive(r2_name, r2, "m");
  require_finite(gap_name, gap, "m");
  if (!(r1 + r2 + gap > Real(0))) {
    std::ostringstream os;
    os.precision(17);
    os << "must be > -(r1 + r2) = " << -(r1 + r2) << " m: the centre distance must be positive";
    throw_invalid(gap_name, gap, "m", os.str());
  }
}

}  // namespace detail

template <class Real>
Real bond_radius(Real r1, Real r2, Real lambda) {
  detail::require_positive("r1", r1, "m");
  detail::require_positive("r2", r2, "m");
  detail::require_radius_multiplier(lambda);
  return detail::finite_result("bond_radius", unchecked::bond_radius(r1, r2, lambda));
}

template <class Real>
Real bond_width(Real r1, Real r2, Real lambda) {
  detail::require_positive("r1", r1, "m");
  detail::require_positive("r2", r2, "m");
  detail::require_radius_multiplier(lambda);
  return detail::finite_result("bond_width", unchecked::bond_width(r1, r2, lambda));
}

template <class Real>
Real cap_height(Real r, Real bond_radius) {
  detail::require_positive("r", r, "m");
  detail::require_in_range("bond_radius", bond_radius, Real(0), r, "m");
  return detail::finite_result("cap_height", unchecked::cap_height(r, bond_radius));
}

template <class Real>
Real lens_cap_height(Real r_own, Real r_other, Real gap) {
  detail::require_particle_pair("r_own", r_own, "r_other", r_other, "gap", gap);
  return detail::finite_result("lens_cap_height", unchecked::lens_cap_height(r_own, r_other, gap));
}

template <class Real>
Real equivalent_diameter(Real r1, Real r2) {
  detail::require_positive("r1", r1, "m");
  detail::require_positive("r2", r2, "m");
  return detail::finite_result("equivalent_diameter", unchecked::equivalent_diameter(r1, r2));
}

template <class Real>
Real slenderness(Real gap, Real bond_width) {
  detail::require_finite("gap", gap, "m");
  detail::require_positive("bond_width", bond_width, "m");
  return detail::finite_result("slenderness", unchecked::slenderness(gap, bond_width));
}

template <class Real>
Real diameter_ratio(Real equivalent_diameter, Real bond_width) {
  detail::require_positive("equivalent_diameter", equivalent_diameter, "m");
  detail::require_positive("bond_width", bond_width, "m");
  return detail::finite_result("diameter_ratio", unchecked::diameter_ratio(equivalent_diameter, bond_width));
}

template <class Real>
BondGeometry<Real> bond_geometry(Real r1, Real r2, Real gap, Real lambda) {
  detail::require_particle_pair("r1", r1, "r2", r2, "gap", gap);
  detail::require_radius_multiplier(lambda);
  const BondGeometry<Real> b = unchecked::bond_geometry(r1, r2, gap, lambda);
  const Real fields[] = {b.bond_radius,       b.bond_width,        b.cap_height_1,    b.cap_height_2,
                         b.lens_cap_height_1, b.lens_cap_height_2, b.centre_distance, b.rim_height,
                         b.equivalent_diameter, b.slenderness,     b.diameter_ratio};
  for (const Real f : fields) detail::require_finite_result("bond_geometry", f);
  return b;
}

template <class Real>
Real hydrate_volume(Real r1, Real r2, Real gap, Real lambda) {
  detail::require_particle_pair("r1", r1, "r2", r2, "gap", gap);
  detail::require_radius_multiplier(lambda);
  return detail::finite_result("hydrate_volume", unchecked::hydrate_volume(r1, r2, gap, lambda));
}

template <class Real>
Real size_effect_volume(Real r1, Real r2, Real gap, Real lambda) {
  detail::require_particle_pair("r1", r1, "r2", r2, "gap", gap);
  detail::require_radius_multiplier(lambda);
  return detail::finite_result("size_effect_volume", unchecked::size_effect_volume(r1, r2, gap, lambda));
}

template <class Real>
bool forms_bond(Real r1, Real r2, Real gap, Real lambda, Real critical_slenderness) {
  detail::require_particle_pair("r1", r1, "r2", r2, "gap", gap);
  detail::require_radius_multiplier(lambda);
  detail::require_non_negative("m_cri", critical_slenderness, "");
  return unchecked::forms_bond(r1, r2, gap, lambda, critical_slenderness);
}

}  // namespace thmc
