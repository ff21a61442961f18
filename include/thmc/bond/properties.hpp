// thmc: the constants of one bond, from its geometry at formation and the hydrate properties of
// its environment (stiffness: Table 2 bottom; resistances: eqs. 6a,b).
#pragma once

#include "thmc/bond/envelope.hpp"
#include "thmc/bond/geometry.hpp"
#include "thmc/bond/stiffness.hpp"
#include "thmc/config.hpp"
#include "thmc/describe.hpp"
#include "thmc/error.hpp"
#include "thmc/hydrate/properties.hpp"

namespace thmc {

/// Per-bond constants used every step by the contact law.
template <class Real>
struct BondProperties {
  Real normal_stiffness;        ///< K_nb (N/m)
  Real rolling_stiffness;       ///< K_rb (N m/rad)
  Real tensile_resistance;      ///< R_nt = sigma_t A_b (N)
  Real compressive_resistance;  ///< R_nc = sigma_c A_b (N)
  Real bond_radius;             ///< R_b (m)
};

/// The hydrate bond part's parameters (paper Table 3 defaults): formation (lambda, m_cri, m_floor)
/// and the step (nu_b). ContactParameters holds them as `bond`.
template <class Real>
struct BondParameters {
  Real radius_multiplier = Real(0.9);      ///< lambda (-), R_b = lambda min(r1, r2); from S_MH (eq. 14)
  Real critical_slenderness = Real(0.05);  ///< m_cri (-): a bond forms where g <= m_cri w_MH
  Real slenderness_floor = Real(0.05);     ///< m_floor (-): stiffness uses max(m, m_floor) (m <= 0 diverges)
  Real poisson_ratio = Real(0.32);         ///< nu_b (-): K_sb = K_nb / (2 (1 + nu_b)), K_tb = K_rb / (1 + nu_b)
};

template <class Real>
struct ParameterTable<BondParameters<Real>> {
  static constexpr const char* prefix = "bond.";
  static constexpr auto table() {
    using P = BondParameters<Real>;
    return std::array<ParameterInfo<P, Real>, 4>{{
        {"radius_multiplier", &P::radius_multiplier, "", {Real(0), Real(1), true, false},
         "lambda: R_b = lambda min(r1, r2); solved from S_MH (eq. 14)"},
        {"critical_slenderness", &P::critical_slenderness, "", non_negative<Real>(),
         "m_cri: a bond forms where g <= m_cri w_MH"},
        {"slenderness_floor", &P::slenderness_floor, "", positive<Real>(),
         "m_floor: the stiffness uses max(m, m_floor)"},
        {"poisson_ratio", &P::poisson_ratio, "", {Real(-1), Real(0.5), true, false},
         "nu_b, Poisson ratio of the hydrate bond: K_sb = K_nb / (2 (1 + nu_b)), K_tb = K_rb / (1 + nu_b)"},
    }};
  }
};

template <class Real>
void validate(const BondParameters<Real>& p) {
  validate_table(p);
}

namespace unchecked {

/// Bond constants for a pair of radii r1, r2 (m) at surface gap g (m) when the bond forms.
template <class Real>
THMC_HD inline BondProperties<Real> bond_properties(Real r1, Real r2, Real gap, const BondParameters<Real>& bond,
                                                    const HydrateProperties<Real>& hydrate) noexcept {
  const Real lambda = bond.radius_multiplier;
  const BondSpringStiffness<Real> k =
      unchecked::bond_spring_stiffness(hydrate.youngs_modulus, r1, r2, gap, lambda, bond.slenderness_floor);
  const Real rb = unchecked::bond_radius(r1, r2, lambda);
  const BondResistances<Real> r =
      unchecked::bond_resistances(hydrate.tensile_strength, hydrate.compressive_strength, rb);
  return {k.normal, k.rolling, r.tensile, r.compressive, rb};
}

}  // namespace unchecked

/// Checked: radii > 0, centre distance > 0, parameters and hydrate properties valid.
template <class Real>
BondProperties<Real> bond_properties(Real r1, Real r2, Real gap, const BondParameters<Real>& bond,
                                     const HydrateProperties<Real>& hydrate) {
  validate(bond);
  detail::require_positive("r1", r1, "m");
  detail::require_positive("r2", r2, "m");
  detail::require_finite("gap", gap, "m");
  if (!(r1 + r2 + gap > Real(0))) detail::throw_invalid("gap", gap, "m", "centre distance r1 + r2 + gap must be > 0");
  detail::require_positive("hydrate.youngs_modulus", hydrate.youngs_modulus, "Pa");
  detail::require_non_negative("hydrate.tensile_strength", hydrate.tensile_strength, "Pa");
  detail::require_non_negative("hydrate.compressive_strength", hydrate.compressive_strength, "Pa");
  detail::require_resolvable_bond(r1, r2, bond.radius_multiplier, bond.slenderness_floor);
  const BondProperties<Real> p = unchecked::bond_properties(r1, r2, gap, bond, hydrate);
  const Real fields[] = {p.normal_stiffness, p.rolling_stiffness, p.tensile_resistance, p.compressive_resistance,
                         p.bond_radius};
  for (const Real f : fields) detail::require_finite_result("bond_properties", f);
  return p;
}

}  // namespace thmc
