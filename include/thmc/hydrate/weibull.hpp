// thmc: Weibull size effect on the hydrate bond strength (eq. 24, docs/physics.md 8).
//
// sigma_2/sigma_1 = (v_1/v_2)^(1/m). The laboratory correlations hold for a 50 mm x 75 mm cylinder; a bond
// of volume v is stronger by alpha_s = (v_ref/v)^(1/m). SizeEffect is either the paper's constant alpha_s = 30
// or that Weibull factor computed per bond from its own volume.
#pragma once

#include <cmath>

#include "thmc/config.hpp"
#include "thmc/describe.hpp"
#include "thmc/enums.hpp"
#include "thmc/error.hpp"

namespace thmc {

enum class SizeEffectKind : Code { constant, weibull };

/// The paper's constant size-effect factor alpha_s [-] (eq. 23, docs/physics.md 8): the default of
/// every SizeEffect, Python argument and host key.
inline constexpr double paper_alpha_s = 30.0;

template <>
struct EnumTable<SizeEffectKind> {
  static constexpr const char* name = "SizeEffectKind";
  static constexpr const char* doc = "Size-effect factor alpha_s of eq. 23: a constant (the paper's, thmc.paper_alpha_s = 30) or Weibull scaling per bond (eq. 24).";
  static constexpr std::array<EnumName<SizeEffectKind>, 2> values{{{"constant", SizeEffectKind::constant}, {"weibull", SizeEffectKind::weibull}}};
};

namespace unchecked {

/// Volume of the reference cylinder, 50 mm diameter x 75 mm height [m^3].
template <class Real = double>
THMC_HD inline Real reference_cylinder_volume() noexcept {
  const Real radius = Real(0.025L), height = Real(0.075L);
  return Real(3.141592653589793238462643383279502884L) * radius * radius * height;
}

/// Strength ratio sigma(v)/sigma(v_ref) = (v_ref/v)^(1/m) [-] (eq. 24); volumes [m^3], modulus m [-].
template <class Real>
THMC_HD inline Real weibull_strength_ratio(Real reference_volume, Real volume, Real weibull_modulus) noexcept {
  return std::exp(std::log(reference_volume / volume) / weibull_modulus);
}

/// Weibull modulus m = ln(v_ref/v) / ln(ratio) [-]: inverse of eq. 24 for the modulus.
template <class Real>
THMC_HD inline Real weibull_modulus_from_ratio(Real ratio, Real reference_volume, Real volume) noexcept {
  return std::log(reference_volume / volume) / std::log(ratio);
}

}  // namespace unchecked

/// Size-effect factor alpha_s of eq. 23: a constant, or Weibull scaling from a reference volume.
template <class Real>
struct SizeEffect {
  SizeEffectKind kind = SizeEffectKind::constant;
  Real alpha = Real(paper_alpha_s);  ///< constant alpha_s [-] (paper_alpha_s), used when kind == constant
  Real weibull_modulus = Real(0);  ///< m [-], used when kind == weibull
  Real reference_volume = unchecked::reference_cylinder_volume<Real>();  ///< v_ref [m^3], used when weibull

  template <class V, class... S>
  static void visit_fields(V& visit, S&... s) {
    visit(FieldInfo{"kind", "", Mirror::keep, "constant or weibull (SizeEffectKind)", int(enum_count<SizeEffectKind>())},
          s.kind...);
    visit(FieldInfo{"alpha", "", Mirror::keep, "constant alpha_s (kind constant)"}, s.alpha...);
    visit(FieldInfo{"weibull_modulus", "", Mirror::keep, "Weibull modulus m (kind weibull)"}, s.weibull_modulus...);
    visit(FieldInfo{"reference_volume", "m^3", Mirror::keep, "v_ref of eq. 24 (kind weibull)"}, s.reference_volume...);
  }

  /// alpha_s [-] for a bond of volume bond_volume [m^3] (ignored when constant). Trusts validated fields.
  THMC_HD Real alpha_s(Real bond_volume) const noexcept {
    return kind == SizeEffectKind::constant
               ? alpha
               : unchecked::weibull_strength_ratio(reference_volume, bond_volume, weibull_modulus);
  }
};

namespace unchecked {

/// alpha_s [-] of a size effect for a bond of volume [m^3] (the volume is ignored when constant).
template <class Real>
THMC_HD inline Real alpha_s(const SizeEffect<Real>& effect, Real bond_volume) noexcept {
  return effect.alpha_s(bond_volume);
}

}  // namespace unchecked

namespace detail {
template <class Real>
void require_size_effect(const SizeEffect<Real>& effect) {
  if (effect.kind == SizeEffectKind::constant) {
    require_positive("size_effect.alpha", effect.alpha, "");
  } else if (effect.kind == SizeEffectKind::weibull) {
    require_positive("size_effect.weibull_modulus", effect.weibull_modulus, "");
    require_positive("size_effect.reference_volume", effect.reference_volume, "m^3");
  } else {
    throw_invalid("size_effect.kind", static_cast<long double>(static_cast<int>(effect.kind)), "",
                  "must be " + enum_names<SizeEffectKind>());
  }
}
}  // namespace detail

/// Validates a size-effect choice (alpha > 0 for a constant; the Weibull parameters positive),
/// naming the field: what a host calls before using one.
template <class Real>
void validate(const SizeEffect<Real>& effect) {
  detail::require_size_effect(effect);
}

/// Reference cylinder volume, 50 mm x 75 mm [m^3].
template <class Real = double>
Real reference_cylinder_volume() {
  return unchecked::reference_cylinder_volume<Real>();
}

/// (v_ref/v)^(1/m) [-] (eq. 24). Checked.
template <class Real>
Real weibull_strength_ratio(Real reference_volume, Real volume, Real weibull_modulus) {
  detail::require_positive("reference volume v_ref", reference_volume, "m^3");
  detail::require_positive("volume v", volume, "m^3");
  detail::require_positive("Weibull modulus m", weibull_modulus, "");
  return detail::finite_result("weibull_strength_ratio",
                               unchecked::weibull_strength_ratio(reference_volume, volume, weibull_modulus));
}

/// m from a strength ratio (inverse of eq. 24) [-]. Checked: the result must be a finite m > 0.
template <class Real>
Real weibull_modulus_from_ratio(Real ratio, Real reference_volume, Real volume) {
  detail::require_positive("strength ratio", ratio, "");
  detail::require_positive("reference volume v_ref", reference_volume, "m^3");
  detail::require_positive("volume v", volume, "m^3");
  const Real m = unchecked::weibull_modulus_from_ratio(ratio, reference_volume, volume);
  if (!(std::isfinite(m) && m > Real(0)))
    detail::throw_invalid("strength ratio", ratio, "",
                          "must be > 1 for v < v_ref and < 1 for v > v_ref (v != v_ref, ratio != 1)");
  return m;
}

/// The paper's constant size effect, alpha_s = alpha [-]. Checked.
template <class Real>
SizeEffect<Real> constant_size_effect(Real alpha) {
  SizeEffect<Real> effect;
  effect.kind = SizeEffectKind::constant;
  effect.alpha = alpha;
  detail::require_size_effect(effect);
  return effect;
}

/// Per-bond Weibull size effect, alpha_s = (v_ref/v_bond)^(1/m) (eq. 24). Checked.
template <class Real>
SizeEffect<Real> weibull_size_effect(Real weibull_modulus,
                                     Real reference_volume = unchecked::reference_cylinder_volume<Real>()) {
  SizeEffect<Real> effect;
  effect.kind = SizeEffectKind::weibull;
  effect.weibull_modulus = weibull_modulus;
  effect.reference_volume = reference_volume;
  detail::require_size_effect(effect);
  return effect;
}

/// alpha_s [-] for a bond of volume [m^3] (required > 0 for a Weibull effect only). Checked.
template <class Real>
Real alpha_s(const SizeEffect<Real>& effect, Real bond_volume) {
  detail::require_size_effect(effect);
  if (effect.kind == SizeEffectKind::weibull) detail::require_positive("bond volume", bond_volume, "m^3");
  return detail::finite_result("alpha_s", unchecked::alpha_s(effect, bond_volume));
}

}  // namespace thmc
