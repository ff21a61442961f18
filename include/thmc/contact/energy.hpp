// thmc: the energy budget of a contact (docs/physics.md section 16), a compile-time feature of the
// law (feature::energy_budget): off, nothing of it is computed or stored.
//
// Stored: the elastic energy of each spring, from the state (Law::stored_energy): 1/2 F^2 / k for
// the incremental springs and the linear normal spring, 2/5 F_n delta for the Hertz spring.
// Dissipated: returned by each step as increments (Forces::energy; no accumulator in the state).
// For an incremental spring F <- R F_old - k du (capped at a slider), the work the host's step does
// on it is the trapezoid -(R F_old + F_new) . du / 2, which a leapfrog or velocity-Verlet host's
// kinetic energy sees summed over steps; the dissipation is that work less the change of the stored
// energy. With du = (R F_old - F_trial) / k it is (R F_old + F_new) . (F_trial - F_new) / (2 k): zero
// while the spring holds, bit for bit. A balance over a run:
//   boundary work = change of kinetic energy + change of stored energy
//                   + sum of (sliding + rolling + twisting + damping + breakage) - sum of stiffness_change.
#pragma once

#include "thmc/config.hpp"
#include "thmc/describe.hpp"
#include "thmc/math/lane.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

/// The energy a step dissipates or releases (J, >= 0 but for rounding), one contact per lane.
template <class L>
struct EnergyIncrements {
  L sliding{0};    ///< particle shear slider, and the shear energy lost when the spheres part
  L rolling{0};    ///< particle rolling slider, and its energy lost when the spheres part
  L twisting{0};   ///< particle twisting slider, and its energy lost when the spheres part
  L damping{0};    ///< the dashpots (damping part)
  L breakage{0};   ///< released by the bond's springs when it breaks in this step
  /// Change of the stored energy at constant force when a stiffness changes with the overlap (the
  /// Hertz-Mindlin tangent stiffnesses; 0 for the linear grains): not work of the host.
  L stiffness_change{0};

  template <class V, class... S>
  static void visit_fields(V& visit, S&... e) {
    visit(FieldInfo{"energy.sliding", "J", Mirror::keep, "dissipated by sliding in this step"}, e.sliding...);
    visit(FieldInfo{"energy.rolling", "J", Mirror::keep, "dissipated by rolling slip in this step"}, e.rolling...);
    visit(FieldInfo{"energy.twisting", "J", Mirror::keep, "dissipated by twisting slip in this step"},
          e.twisting...);
    visit(FieldInfo{"energy.damping", "J", Mirror::keep, "dissipated by the dashpots in this step"}, e.damping...);
    visit(FieldInfo{"energy.breakage", "J", Mirror::keep, "released by a bond breaking in this step"},
          e.breakage...);
    visit(FieldInfo{"energy.stiffness_change", "J", Mirror::keep,
                    "change of stored energy at constant force from stiffness changes in this step"},
          e.stiffness_change...);
  }
  /// Dissipated and released in all: sliding + rolling + twisting + damping + breakage.
  THMC_HD L dissipated() const noexcept { return sliding + rolling + twisting + damping + breakage; }
  THMC_HD EnergyIncrements& operator+=(const EnergyIncrements& o) noexcept {
    sliding += o.sliding;
    rolling += o.rolling;
    twisting += o.twisting;
    damping += o.damping;
    breakage += o.breakage;
    stiffness_change += o.stiffness_change;
    return *this;
  }
};

/// The elastic energy stored in a contact's springs (J).
template <class Real>
struct StoredEnergy {
  Real particle_normal = 0, particle_shear = 0, particle_rolling = 0, particle_twisting = 0;
  Real bond_normal = 0, bond_shear = 0, bond_rolling = 0, bond_twisting = 0;

  THMC_HD Real particle() const noexcept { return particle_normal + particle_shear + particle_rolling + particle_twisting; }
  THMC_HD Real bond() const noexcept { return bond_normal + bond_shear + bond_rolling + bond_twisting; }
  THMC_HD Real total() const noexcept { return particle() + bond(); }
  THMC_HD StoredEnergy& operator+=(const StoredEnergy& o) noexcept {
    particle_normal += o.particle_normal;
    particle_shear += o.particle_shear;
    particle_rolling += o.particle_rolling;
    particle_twisting += o.particle_twisting;
    bond_normal += o.bond_normal;
    bond_shear += o.bond_shear;
    bond_rolling += o.bond_rolling;
    bond_twisting += o.bond_twisting;
    return *this;
  }
};

namespace detail {
template <class L>
THMC_HD THMC_INLINE L inner(const Vec3<L>& a, const Vec3<L>& b) noexcept { return dot(a, b); }
template <class L>
THMC_HD THMC_INLINE L inner(const L& a, const L& b) noexcept { return a * b; }
/// The lanes where a and b differ.
template <class L>
THMC_HD THMC_INLINE auto differs(const Vec3<L>& a, const Vec3<L>& b) noexcept {
  return (a.x != b.x) || (a.y != b.y) || (a.z != b.z);
}
template <class L>
THMC_HD THMC_INLINE auto differs(const L& a, const L& b) noexcept {
  return a != b;
}
/// 1/2 |F|^2 / k, 0 where k is not positive (a spring that is not there).
template <class L, class X>
THMC_HD THMC_INLINE L spring_energy(const X& force, const L& k) noexcept {
  return lane::select(k > L(0), inner(force, force) / (L(2) * k), L(0));
}
/// What an incremental spring dissipates in a step: (R F_old + F_new) . (F_trial - F_new) / (2 k).
template <class L, class X>
THMC_HD THMC_INLINE L slip_dissipation(const X& old_rotated, const X& trial, const X& now, const L& k) noexcept {
  return lane::select(k > L(0), inner(old_rotated + now, trial - now) / (L(2) * k), L(0));
}
}  // namespace detail

}  // namespace thmc
