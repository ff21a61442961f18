// thmc: viscous contact damping, a part of the contact law that is off unless composed in
// (docs/physics.md section 15). While the spheres overlap, normal and tangential dashpots act at
// the contact point:
//   F_d,i = -c_n (v_rel . n) n - c_t v_t,    c = gamma sqrt(m* k),   m* = m_i m_j / (m_i + m_j),
// with k the grain law's tangent stiffness (K_np, K_sp for the linear grains: a constant dashpot;
// 2 E* a, 8 G* a for Hertz-Mindlin: the Tsuji et al. (1992) dashpot c ~ delta^(1/4)). Both give a
// restitution coefficient that does not depend on the impact velocity, and a damping ratio
// c / (2 sqrt(m* k)) = gamma / 2 that the critical time step accounts for
// (pair_critical_time_step with a damping ratio, damped_step_factor). gamma follows from the restitution e asked for:
//   linear:  gamma = 2 beta,  beta = -ln e / sqrt(pi^2 + ln^2 e)      (closed form)
//   Hertz:   gamma = sqrt(2/3) alpha(e), alpha from y'' = -y^1.5 - alpha y^0.25 y'   (solved once)
// The dashpot force is not capped (it may pull at the end of an impact, as the closed forms
// assume); the tangential one adds to the friction-capped spring force.
#pragma once

#include <array>
#include <cmath>

#include "thmc/config.hpp"
#include "thmc/contact/part.hpp"
#include "thmc/describe.hpp"
#include "thmc/error.hpp"
#include "thmc/math/lane.hpp"
#include "thmc/math/roots.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

/// Run-constant parameters of the dashpots (validated once with validate()).
template <class Real>
struct DampingParameters {
  Real normal_coefficient = Real(0);      ///< gamma_n: c_n = gamma_n sqrt(m* k_n) (-)
  Real tangential_coefficient = Real(0);  ///< gamma_t: c_t = gamma_t sqrt(m* k_s) (-)
};

template <class Real>
struct ParameterTable<DampingParameters<Real>> {
  static constexpr const char* prefix = "damping.";
  static constexpr auto table() {
    using P = DampingParameters<Real>;
    return std::array<ParameterInfo<P, Real>, 2>{{
        {"normal_coefficient", &P::normal_coefficient, "", non_negative<Real>(),
         "gamma_n: normal dashpot c_n = gamma_n sqrt(m* k_n); damping_coefficient(e) gives it"},
        {"tangential_coefficient", &P::tangential_coefficient, "", non_negative<Real>(),
         "gamma_t: tangential dashpot c_t = gamma_t sqrt(m* k_s)"},
    }};
  }
};

template <class Real>
void validate(const DampingParameters<Real>& p) {
  validate_table(p);
}

namespace unchecked {
/// gamma of the linear spring-dashpot with restitution e in (0, 1]: 2 beta, beta = -ln e /
/// sqrt(pi^2 + ln^2 e) (half a period of the damped oscillator).
template <class Real>
Real linear_damping_coefficient(Real restitution) noexcept {
  const Real l = std::log(restitution);
  return Real(-2) * l / std::sqrt(Real(9.8696044010893586188344909998761511L) + l * l);
}

/// Restitution of the Hertzian impact with Tsuji's dashpot: y'' = -y^1.5 - alpha y^0.25 y',
/// y(0) = 0, y'(0) = 1 (overlap and time scaled by the impact), e = -y' where y returns to 0.
/// Classical Runge-Kutta at a step of 1/32000 of the undamped impact (the root y^0.25 makes the
/// ends first order: e to about 3e-7, docs/physics.md section 15). alpha in [0, 2].
inline double tsuji_restitution(double alpha) noexcept {
  const double h = 1.0e-4;
  const auto accel = [alpha](double y, double v) {
    return y > 0 ? -y * std::sqrt(y) - alpha * std::sqrt(std::sqrt(y)) * v : 0.0;
  };
  double y = 0, v = 1;
  for (int n = 0; n < 10000000; ++n) {
    const double k1y = v, k1v = accel(y, v);
    const double k2y = v + h / 2 * k1v, k2v = accel(y + h / 2 * k1y, v + h / 2 * k1v);
    const double k3y = v + h / 2 * k2v, k3v = accel(y + h / 2 * k2y, v + h / 2 * k2v);
    const double k4y = v + h * k3v, k4v = accel(y + h * k3y, v + h * k3v);
    const double y1 = y + h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
    const double v1 = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (n > 0 && y1 <= 0) return -(v + (v1 - v) * (y / (y - y1)));  // the crossing, linearly placed
    y = y1;
    v = v1;
  }
  return 0.0;
}

/// gamma of the Hertz-Mindlin grains (Tsuji dashpot on the tangent stiffness 2 E* a) with
/// restitution e in [0.01, 1]: sqrt(2/3) alpha, alpha solved from tsuji_restitution(alpha) = e.
template <class Real>
Real hertz_damping_coefficient(Real restitution) noexcept {
  if (!(restitution < Real(1))) return Real(0);
  const auto f = [restitution](double alpha) { return tsuji_restitution(alpha) - double(restitution); };
  const math::RootResult<double> r = math::brent(f, 0.0, 2.0, 1e-10, 100);
  return Real(std::sqrt(2.0 / 3.0) * r.root);
}
}  // namespace unchecked

/// The damping part: dashpots set by DampingParameters; stores nothing.
template <class Real>
struct ViscousDamping {
  using Parameters = DampingParameters<Real>;
  template <class L>
  using StateOf = detail::EmptySlice<2>;
  using State = StateOf<Real>;
  static constexpr bool is_damping = true;

  /// Adds the dashpot forces of the lanes that touch to the particle part's (sums).
  template <class Params, class S, class L, class Sums>
  THMC_HD THMC_INLINE static void step(const Params& params, const S&, S&, const ContactStep<L>& c,
                                       const ParticleContact<L>& contact, Sums& sums) noexcept {
    if (lane::none(contact.touching)) return;
    const ContactFrame<L>& f = c.frame;
    const L cn = L(params.damping.normal_coefficient) * lane::sqrt(c.effective_mass * contact.normal_stiffness);
    const L ct = L(params.damping.tangential_coefficient) * lane::sqrt(c.effective_mass * contact.shear_stiffness);
    const Vec3<L> tangential = f.tangential_velocity * (-ct);
    const Vec3<L> force = f.normal * (-(cn * f.approach_rate)) + tangential;
    const Vec3<L> zero = lane::zero3<L>();
    sums.particle_force_i += lane::select(contact.touching, force, zero);
    sums.shear_i += lane::select(contact.touching, tangential, zero);
    if constexpr (Sums::energy_budget)  // the dashpots' work over the step's rates (section 16)
      sums.energy.damping += lane::select(contact.touching,
                                          (cn * f.approach_rate * f.approach_rate +
                                           ct * dot(f.tangential_velocity, f.tangential_velocity)) * c.dt,
                                          L(0));
  }

  /// Damping ratio of the pair's modes, c / (2 sqrt(m* k)) (-): the largest of gamma_n, gamma_t over 2.
  template <class Params>
  static Real damping_ratio(const Params& params) noexcept {
    return std::fmax(params.damping.normal_coefficient, params.damping.tangential_coefficient) / Real(2);
  }
};

}  // namespace thmc
