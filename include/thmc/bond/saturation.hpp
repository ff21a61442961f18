// thmc: hydrate saturation of a packing and the radius multiplier that gives a target saturation
// (paper eq. 14, docs/physics.md section 3).
//
// Input: candidate pairs (any forward range whose elements have members r1, r2, gap in m, e.g.
// ParticlePair) and the void volume V_V (m^3). At radius multiplier lambda a pair is bonded when
// forms_bond() holds; S_MH(lambda) = sum of the bonded hydrate volumes / V_V. S_MH rises with lambda
// and jumps up wherever a new pair starts to bond (g = m_cri w_MH), so the inverse is solved with a
// bracketing method, and a target inside a jump is reported as such.
#pragma once

#include <climits>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <sstream>
#include <string>

#include "thmc/bond/geometry.hpp"
#include "thmc/config.hpp"
#include "thmc/enums.hpp"
#include "thmc/error.hpp"
#include "thmc/math/roots.hpp"

namespace thmc {

/// One candidate pair of a packing.
template <class Real>
struct ParticlePair {
  Real r1;   ///< radius of particle 1 (m)
  Real r2;   ///< radius of particle 2 (m)
  Real gap;  ///< surface gap g = d - r1 - r2 (m), < 0 when overlapping
};

template <class Real>
struct SaturationResult {
  Real saturation;           ///< S_MH = V_MH / V_V (-)
  Real hydrate_volume;       ///< V_MH, summed over the bonded pairs (m^3)
  std::size_t bonded_pairs;  ///< pairs that satisfy the creation rule
};

enum class RadiusMultiplierStatus : Code {
  converged,         ///< |S_MH(lambda) - target| <= tolerance
  inside_jump,       ///< the target lies in a jump of S_MH (the bonded set changes at lambda)
  resolution_limit,  ///< bracket at floating-point resolution, no jump: tolerance below rounding
  max_iterations,    ///< budget spent; the best point so far is reported
  unreachable        ///< target <= 0 or above S_MH(lambda = 1); lambda = 1 is reported
};

template <>
struct EnumTable<RadiusMultiplierStatus> {
  static constexpr const char* name = "RadiusMultiplierStatus";
  static constexpr const char* doc = "Outcome of solve_radius_multiplier (eq. 14 inverted for lambda).";
  static constexpr std::array<EnumName<RadiusMultiplierStatus>, 5> values{
      {{"converged", RadiusMultiplierStatus::converged},
       {"inside_jump", RadiusMultiplierStatus::inside_jump},
       {"resolution_limit", RadiusMultiplierStatus::resolution_limit},
       {"max_iterations", RadiusMultiplierStatus::max_iterations},
       {"unreachable", RadiusMultiplierStatus::unreachable}}};
};

template <class Real>
struct RadiusMultiplierResult {
  Real lambda;               ///< the evaluated radius multiplier closest to the target (-)
  Real achieved_saturation;  ///< S_MH at lambda (-)
  std::size_t bonded_pairs;  ///< bonded pairs at lambda
  int iterations;            ///< evaluations of S_MH (passes over the pairs) made by the solver
  RadiusMultiplierStatus status;
  Real lambda_below;         ///< final bracket: largest evaluated lambda with S_MH < target (0: none)
  Real saturation_below;     ///< S_MH at lambda_below (-)
  Real lambda_above;         ///< final bracket: smallest evaluated lambda with S_MH > target
  Real saturation_above;     ///< S_MH at lambda_above (-)
};

namespace unchecked {

/// S_MH = V_MH / V_V (eq. 14) of the pairs in [first, last) at radius multiplier lambda; a pair counts
/// when forms_bond(r1, r2, gap, lambda, m_cri). One pass, no allocation.
template <class Real, class ForwardIt>
THMC_HD SaturationResult<Real> hydrate_saturation(ForwardIt first, ForwardIt last, Real void_volume, Real lambda,
                                                  Real critical_slenderness) noexcept {
  Real volume = Real(0);
  std::size_t bonded = 0;
  for (; first != last; ++first) {
    const auto& p = *first;
    const Real r1 = p.r1, r2 = p.r2, gap = p.gap;
    if (!unchecked::forms_bond(r1, r2, gap, lambda, critical_slenderness)) continue;
    ++bonded;
    volume += unchecked::hydrate_volume(r1, r2, gap, lambda);
  }
  return {volume / void_volume, volume, bonded};
}

}  // namespace unchecked

namespace detail {

/// S_MH(lambda) - target for the bracketed solver, with the accepted band |.| <= tolerance mapped
/// to exactly 0 (the solver stops there). Counts the passes over the pairs and keeps the tightest
/// evaluated bracket and the evaluated point closest to the target.
template <class Real, class ForwardIt>
struct SaturationResidual {
  ForwardIt first, last;
  Real void_volume, target, critical_slenderness, tolerance;
  SaturationResult<Real> at_one;  // S_MH(1), computed before the solve
  int passes;
  Real lambda_below, lambda_above, lambda_best;
  SaturationResult<Real> below, above, best;

  THMC_HD static Real distance(Real a, Real b) noexcept { return a < b ? b - a : a - b; }

  THMC_HD Real operator()(Real lambda) noexcept {
    if (!(lambda > Real(0))) return -target;  // S_MH(0+) = 0: known, no pass
    SaturationResult<Real> s = at_one;
    if (lambda < Real(1)) {
      s = unchecked::hydrate_saturation(first, last, void_volume, lambda, critical_slenderness);
      ++passes;
    }
    const Real residual = s.saturation - target;
    if (residual < Real(0) && lambda > lambda_below) {
      lambda_below = lambda;
      below = s;
    } else if (residual > Real(0) && lambda < lambda_above) {
      lambda_above = lambda;
      above = s;
    }
    if (distance(s.saturation, target) < distance(best.saturation, target)) {
      lambda_best = lambda;
      best = s;
    }
    return distance(s.saturation, target) <= tolerance ? Real(0) : residual;
  }
};

}  // namespace detail

namespace unchecked {

/// lambda in (0, 1] with S_MH(lambda) = target_saturation to within `tolerance` (absolute, on S_MH),
/// by Brent's method on [0, 1] (math/roots.hpp). `iterations` counts passes over the pairs
/// (S_MH(1) included), at most max_iterations. Never throws: an unreachable target comes back as
/// status unreachable with lambda = 1 and the maximum S_MH(1).
template <class Real, class ForwardIt>
THMC_HD RadiusMultiplierResult<Real> solve_radius_multiplier(ForwardIt first, ForwardIt last, Real void_volume,
                                                             Real target_saturation, Real critical_slenderness,
                                                             Real tolerance, int max_iterations) noexcept {
  const SaturationResult<Real> at_one =
      unchecked::hydrate_saturation(first, last, void_volume, Real(1), critical_slenderness);
  RadiusMultiplierResult<Real> r{Real(1), at_one.saturation, at_one.bonded_pairs, 1,
                                 RadiusMultiplierStatus::unreachable, Real(0), Real(0), Real(1), at_one.saturation};
  if (!(target_saturation > Real(0)) || !(target_saturation <= at_one.saturation + tolerance)) return r;
  if (at_one.saturation - target_saturation <= tolerance) {
    r.status = RadiusMultiplierStatus::converged;
    return r;
  }
  if (max_iterations <= 1) {
    r.status = RadiusMultiplierStatus::max_iterations;
    return r;
  }

  detail::SaturationResidual<Real, ForwardIt> f{first, last, void_volume, target_saturation, critical_slenderness,
                                                tolerance, at_one, 1, Real(0), Real(1), Real(1),
                                                SaturationResult<Real>{Real(0), Real(0), 0}, at_one, at_one};
  // Brent's first two calls (lambda = 0 and 1) need no pass; each further call is one pass.
  const int budget = max_iterations < INT_MAX ? max_iterations + 1 : max_iterations;
  const math::RootResult<Real> root = math::brent(f, Real(0), Real(1), Real(0), budget);

  r.lambda = f.lambda_best;
  r.achieved_saturation = f.best.saturation;
  r.bonded_pairs = f.best.bonded_pairs;
  r.iterations = f.passes;
  r.lambda_below = f.lambda_below;
  r.saturation_below = f.below.saturation;
  r.lambda_above = f.lambda_above;
  r.saturation_above = f.above.saturation;
  if (f.distance(f.best.saturation, target_saturation) <= tolerance)
    r.status = RadiusMultiplierStatus::converged;
  else if (root.status == math::RootStatus::max_iterations)
    r.status = RadiusMultiplierStatus::max_iterations;
  else  // the bracket closed on a point where S_MH steps over the target
    r.status = f.below.bonded_pairs != f.above.bonded_pairs || !(f.lambda_below > Real(0))
                   ? RadiusMultiplierStatus::inside_jump
                   : RadiusMultiplierStatus::resolution_limit;
  return r;
}

}  // namespace unchecked

// ---- checked host entry points ----

namespace detail {

/// Every pair: r1, r2 > 0, finite gap, positive centre distance; the message names pairs[i].field.
template <class ForwardIt>
void require_particle_pairs(ForwardIt first, ForwardIt last) {
  std::size_t i = 0;
  for (; first != last; ++first, ++i) {
    const auto& p = *first;
    const auto r1 = p.r1, r2 = p.r2, gap = p.gap;
    if (!(std::isfinite(r1) && r1 > 0) || !(std::isfinite(r2) && r2 > 0) || !std::isfinite(gap) ||
        !(r1 + r2 + gap > 0)) {
      std::ostringstream prefix;
      prefix << "pairs[" << i << "].";
      const std::string r1_name = prefix.str() + "r1", r2_name = prefix.str() + "r2",
                        gap_name = prefix.str() + "gap";
      require_particle_pair(r1_name.c_str(), r1, r2_name.c_str(), r2, gap_name.c_str(), gap);
    }
  }
}

}  // namespace detail

/// S_MH at lambda (eq. 14), validating every pair, void_volume > 0, lambda in (0, 1], m_cri >= 0.
template <class Real, class ForwardIt>
SaturationResult<Real> hydrate_saturation(ForwardIt first, ForwardIt last, Real void_volume, Real lambda,
                                          Real critical_slenderness) {
  detail::require_particle_pairs(first, last);
  detail::require_positive("void_volume", void_volume, "m^3");
  detail::require_radius_multiplier(lambda);
  detail::require_non_negative("m_cri", critical_slenderness, "");
  const SaturationResult<Real> s =
      unchecked::hydrate_saturation(first, last, void_volume, lambda, critical_slenderness);
  detail::require_finite_result("hydrate_saturation (hydrate_volume)", s.hydrate_volume);
  detail::require_finite_result("hydrate_saturation (saturation)", s.saturation);
  return s;
}

template <class Real, class Range>
SaturationResult<Real> hydrate_saturation(const Range& pairs, Real void_volume, Real lambda,
                                          Real critical_slenderness) {
  return thmc::hydrate_saturation(std::begin(pairs), std::end(pairs), void_volume, lambda, critical_slenderness);
}

/// The radius multiplier for a target S_MH (see unchecked::solve_radius_multiplier). Throws
/// thmc::invalid_argument for invalid pairs, void_volume <= 0, target <= 0, m_cri < 0,
/// tolerance <= 0, max_iterations < 1, and for a target above the maximum S_MH(lambda = 1)
/// (the message gives that maximum). A target inside a jump is a status, not an error.
template <class Real, class ForwardIt>
RadiusMultiplierResult<Real> solve_radius_multiplier(ForwardIt first, ForwardIt last, Real void_volume,
                                                     Real target_saturation, Real critical_slenderness,
                                                     Real tolerance, int max_iterations) {
  detail::require_particle_pairs(first, last);
  detail::require_positive("void_volume", void_volume, "m^3");
  detail::require_positive("target_saturation", target_saturation, "");
  detail::require_non_negative("m_cri", critical_slenderness, "");
  detail::require_positive("tolerance", tolerance, "");
  if (max_iterations < 1) detail::throw_invalid("max_iterations", max_iterations, "", "must be >= 1");
  const RadiusMultiplierResult<Real> r = unchecked::solve_radius_multiplier(
      first, last, void_volume, target_saturation, critical_slenderness, tolerance, max_iterations);
  if (r.status == RadiusMultiplierStatus::unreachable) {
    std::ostringstream os;
    os.precision(17);
    os << "must be <= the maximum achievable S_MH = " << r.achieved_saturation << " (lambda = 1, "
       << r.bonded_pairs << " bonded pairs, void_volume = " << void_volume << " m^3)";
    detail::throw_invalid("target_saturation", target_saturation, "", os.str());
  }
  detail::require_finite_result("solve_radius_multiplier (achieved_saturation)", r.achieved_saturation);
  detail::require_finite_result("solve_radius_multiplier (saturation_below)", r.saturation_below);
  detail::require_finite_result("solve_radius_multiplier (saturation_above)", r.saturation_above);
  return r;
}

template <class Real, class Range>
RadiusMultiplierResult<Real> solve_radius_multiplier(const Range& pairs, Real void_volume, Real target_saturation,
                                                     Real critical_slenderness, Real tolerance, int max_iterations) {
  return thmc::solve_radius_multiplier(std::begin(pairs), std::end(pairs), void_volume, target_saturation,
                                 critical_slenderness, tolerance, max_iterations);
}

}  // namespace thmc
