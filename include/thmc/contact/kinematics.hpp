// thmc: contact frame and relative motion of a sphere pair, from what every DEM host has.
#pragma once

#include <cmath>
#include <limits>

#include "thmc/config.hpp"
#include "thmc/describe.hpp"
#include "thmc/math/lane.hpp"
#include "thmc/math/vec3.hpp"

namespace thmc {

/// Positions (m), velocities (m/s), angular velocities (rad/s) and radii (m) of spheres i and j.
/// (Real: one pair; a SIMD pack: one pair per lane, thmc/math/lane.hpp. So for every struct here.)
template <class Real>
struct PairKinematics {
  Vec3<Real> position_i, position_j;
  Vec3<Real> velocity_i, velocity_j;
  Vec3<Real> angular_velocity_i, angular_velocity_j;
  Real radius_i, radius_j;

  template <class V, class... S>
  static void visit_fields(V& visit, S&... k) {
    visit(FieldInfo{"position_i", "m", Mirror::keep, "centre of sphere i"}, k.position_i...);
    visit(FieldInfo{"position_j", "m", Mirror::keep, "centre of sphere j"}, k.position_j...);
    visit(FieldInfo{"velocity_i", "m/s", Mirror::keep, "velocity of sphere i"}, k.velocity_i...);
    visit(FieldInfo{"velocity_j", "m/s", Mirror::keep, "velocity of sphere j"}, k.velocity_j...);
    visit(FieldInfo{"angular_velocity_i", "rad/s", Mirror::keep, "angular velocity of sphere i"}, k.angular_velocity_i...);
    visit(FieldInfo{"angular_velocity_j", "rad/s", Mirror::keep, "angular velocity of sphere j"}, k.angular_velocity_j...);
    visit(FieldInfo{"radius_i", "m", Mirror::keep, "radius of sphere i"}, k.radius_i...);
    visit(FieldInfo{"radius_j", "m", Mirror::keep, "radius of sphere j"}, k.radius_j...);
  }
};

/// Contact frame and relative motion of i with respect to j, evaluated at a common contact point
/// (the middle of the gap or overlap), so a rigid motion of the pair produces no relative motion.
template <class Real>
struct ContactFrame {
  Vec3<Real> normal;        ///< unit normal from i to j
  Real distance;            ///< centre distance (m)
  Real gap;                 ///< surface gap = distance - r_i - r_j (m); < 0 when the spheres overlap
  Real lever_i, lever_j;    ///< distance from each centre to the contact point (m)
  Real approach_rate;       ///< (v_i - v_j) . n: rate of compression (m/s), > 0 when closing
  Vec3<Real> tangential_velocity;  ///< tangential velocity of i relative to j at the contact point (m/s)
  Vec3<Real> rolling_rate;  ///< tangential part of w_i - w_j (rad/s)
  Real twisting_rate;       ///< (w_i - w_j) . n (rad/s)
  Real mean_spin;           ///< (w_i + w_j) . n / 2: spin of the pair about the normal (rad/s)
  Vec3<Real> mean_angular_velocity;  ///< (w_i + w_j) / 2 (rad/s); w_i / 2 for a sphere on a plane
};

/// Builds the contact frame. For coincident centres (distance below the smallest normal number,
/// where the normal is undefined) the normal is `fallback_normal` (the contact's previous normal),
/// or +z when that is zero: finite forces, never NaN (docs/physics.md section 11).
template <class L>
THMC_HD THMC_INLINE ContactFrame<L> contact_frame(const PairKinematics<L>& k,
                                             const Vec3<L>& fallback_normal = lane::zero3<L>()) noexcept {
  using Real = lane::scalar_t<L>;
  ContactFrame<L> f;
  const Vec3<L> d = k.position_j - k.position_i;
  f.distance = lane::sqrt(dot(d, d));
  const auto resolved = f.distance >= L(std::numeric_limits<Real>::min());
  // (d / distance is written in both arms on purpose: hoisting it costs 20 instructions per bonded
  // block in the batch kernel, measured.)
  if (lane::all(resolved)) {
    f.normal = d * (L(1) / f.distance);
  } else {
    const auto have_fallback = dot(fallback_normal, fallback_normal) > L(0);
    const Vec3<L> unresolved = lane::select(have_fallback, fallback_normal, Vec3<L>{L(0), L(0), L(1)});
    f.normal = lane::select(resolved, d * (L(1) / f.distance), unresolved);
  }
  f.gap = f.distance - (k.radius_i + k.radius_j);  // symmetric in i <-> j, bit for bit
  f.lever_i = k.radius_i + f.gap * L(Real(0.5));
  f.lever_j = k.radius_j + f.gap * L(Real(0.5));
  const Vec3<L>& n = f.normal;
  const Vec3<L> dv = k.velocity_i - k.velocity_j;
  const Vec3<L> v_rel = dv + cross(k.angular_velocity_i * f.lever_i + k.angular_velocity_j * f.lever_j, n);
  f.approach_rate = dot(dv, n);
  f.tangential_velocity = v_rel - n * dot(v_rel, n);
  const Vec3<L> w_rel = k.angular_velocity_i - k.angular_velocity_j;
  f.twisting_rate = dot(w_rel, n);
  f.rolling_rate = w_rel - n * f.twisting_rate;
  f.mean_angular_velocity = (k.angular_velocity_i + k.angular_velocity_j) * L(Real(0.5));
  f.mean_spin = dot(f.mean_angular_velocity, n);
  return f;
}

/// When a host's velocities are taken, relative to the positions x_n it passes (docs/physics.md
/// section 11). The law is centred in time for one convention; pick the one your host has.
/// HalfStepVelocities (the default): v_(n-1/2) = (x_n - x_(n-1)) / dt, as leapfrog, and velocity
/// Verlet as LAMMPS runs it (forces after the drift, with the half-kicked velocity), pass.
struct HalfStepVelocities {
  static constexpr bool half_step = true;
  static constexpr const char* name = "half_step";
};
/// OnStepVelocities: velocities of the same instant as x_n (v_n, or an estimate such as
/// v_(n-1/2) + a_(n-1) dt / 2). Its explicit time step is 1/sqrt(2) of the half-step one
/// (velocity_timing_step_factor).
struct OnStepVelocities {
  static constexpr bool half_step = false;
  static constexpr const char* name = "on_step";
};
/// The factor on pair_critical_time_step for a host of velocity timing T: 1 for half-step
/// velocities (leapfrog's omega dt < 2), 1/sqrt(2) for on-step ones (omega dt < sqrt(2) for a
/// rate spring driven by v_(n-1/2) + a_(n-1) dt / 2; docs/physics.md section 12).
template <class T>
constexpr double velocity_timing_step_factor() noexcept {
  return T::half_step ? 1.0 : 0.70710678118654752440;
}

/// The rotation that carries tangential history vectors from the previous contact frame into the
/// current one: the smallest rotation taking the old normal a onto the new normal b, then the
/// pair's spin about b over dt (for a half-step host the mean spin about the mid-step normal m,
/// the axis its spins turned about; for an on-step host about b). A rotation, not a projection, so
/// magnitudes are kept. Built once per step, applied to every history vector of the contact.
template <class Real>
struct HistoryRotation {
  Vec3<Real> normal_sum;  ///< a + b
  Real tilt_scale;        ///< 1 / (1 + a . b)
  Vec3<Real> normal;      ///< b, the new normal
  Real cos_minus_1;       ///< cos(spin angle) - 1
  Real sin_spin;          ///< sin(spin angle)
  Real half_cos_minus_1;  ///< cos(spin angle / 2) - 1: carries the mid-step rates to the step's end
  Real half_sin;          ///< sin(spin angle / 2)
  Real mid_scale;         ///< 1 / |a + b|: the mid-step normal is m = (a + b) mid_scale (0 for a reversed normal)
  Real arc_scale;         ///< -(|w_mean| dt)^2 / 12: the chord of the step's turn against its arc (half-step host; 0 otherwise)
};

namespace detail {
// cos a - 1 and sin a from std::sin in the lanes of `large` (the rare spin angles above 1e-3 rad);
// by value, so nothing of the inlined step has to live in memory for it.
template <class L>
struct SpinTerms {
  L cos_minus_1, sin_spin, half_cos_minus_1, half_sin;
};
template <class L, class M>
THMC_HD THMC_NOINLINE SpinTerms<L> exact_spin(SpinTerms<L> t, const L angle, const M large) noexcept {
  using Real = lane::scalar_t<L>;
  lane::for_each_lane(large, [&](std::size_t l) {
    const Real al = lane::get(angle, l);
    const Real h = std::sin(al / 2), q = std::sin(al / 4);
    lane::set(t.cos_minus_1, l, Real(-2) * h * h);
    lane::set(t.sin_spin, l, std::sin(al));
    lane::set(t.half_cos_minus_1, l, Real(-2) * q * q);
    lane::set(t.half_sin, l, h);
  });
  return t;
}
}  // namespace detail

/// With HalfStep, the half-angle terms that carry a half-step host's mid-step rates to the end of
/// the step too (mid_step_rates; zero otherwise: an on-step host's rates are of the step's end).
template <class L, bool HalfStep = true>
THMC_HD THMC_INLINE HistoryRotation<L> history_rotation(const Vec3<L>& old_normal, const ContactFrame<L>& f,
                                                   const L& dt) noexcept {
  using Real = lane::scalar_t<L>;
  HistoryRotation<L> r;
  r.normal_sum = old_normal + f.normal;
  // 1 + a.b vanishes for a normal reversed within the step, where the smallest rotation is
  // undefined: then the history vectors are kept as they are (tangent to a and to b = -a).
  const L one_plus_cos = L(1) + dot(old_normal, f.normal);
  const auto reversed = !(one_plus_cos > L(Real(64) * std::numeric_limits<Real>::epsilon()));
  r.tilt_scale = lane::select(reversed, L(0), L(1) / one_plus_cos);
  r.normal = f.normal;
  r.mid_scale = lane::sqrt(L(Real(0.5)) * r.tilt_scale);
  // A half-step host's spins turned the pair about the mid-step normal m; an on-step host's are of
  // b. (With a == b the two are the same to the bit.)
  L spin = f.mean_spin;
  if constexpr (HalfStep)
    spin = lane::select(reversed, f.mean_spin, dot(f.mean_angular_velocity, r.normal_sum) * r.mid_scale);
  // cos a - 1 = -2 sin^2(a/2) and sin a; Taylor series for the small angles of a DEM step
  // (truncation below 1e-20 for |a| < 1e-3 rad), std::sin lane by lane beyond.
  const L angle = spin * dt;
  const L a2 = angle * angle;
  const auto small = a2 < L(Real(1e-6));
  r.cos_minus_1 = -a2 * (L(Real(0.5)) - a2 / L(24));
  r.sin_spin = angle * (L(1) - a2 / L(6) + a2 * a2 / L(120));
  if constexpr (HalfStep) {
    const L h2 = a2 * L(Real(0.25));
    r.half_cos_minus_1 = -h2 * (L(Real(0.5)) - h2 / L(24));
    r.half_sin = angle * L(Real(0.5)) * (L(1) - h2 / L(6) + h2 * h2 / L(120));
    r.arc_scale = dot(f.mean_angular_velocity, f.mean_angular_velocity) * (dt * dt) * L(Real(-1.0 / 12.0));
  } else {
    r.half_cos_minus_1 = r.half_sin = r.arc_scale = L(0);
  }
  if (!lane::all(small)) {
    const detail::SpinTerms<L> t = detail::exact_spin(
        detail::SpinTerms<L>{r.cos_minus_1, r.sin_spin, r.half_cos_minus_1, r.half_sin}, angle, !small);
    r.cos_minus_1 = t.cos_minus_1;
    r.sin_spin = t.sin_spin;
    if constexpr (HalfStep) {
      r.half_cos_minus_1 = t.half_cos_minus_1;
      r.half_sin = t.half_sin;
    }
  }
  return r;
}

/// Applies the rotation to a history vector v tangential to the old normal a. The smallest
/// rotation taking a onto b is R = I - (a + b)(a + b)^T / (1 + a.b) + 2 b a^T, which for v . a = 0
/// is v - (b . v) / (1 + a.b) (a + b); the spin then adds (cos - 1) v + sin (b x v). Both stages add
/// a small update to v, so rounding does not bias the magnitude step after step. No projection is
/// needed: for v = v_t + e a the first stage leaves no component along b (b . (a + b) = 1 + a.b),
/// so a rounding-level normal component never accumulates.
template <class L>
THMC_HD THMC_INLINE Vec3<L> rotate_history(const HistoryRotation<L>& r, Vec3<L> v) noexcept {
  v -= r.normal_sum * (dot(r.normal, v) * r.tilt_scale);
  return v + v * r.cos_minus_1 + cross(r.normal, v) * r.sin_spin;
}

/// The frame's relative rates over the step that led to it, for the incremental springs. A host's
/// step moves the pair by x_n - x_(n-1) = v_(n-1/2) dt (leapfrog, velocity Verlet). Split along the
/// mid-step normal m = (a + b) / |a + b| (a the previous normal, b the current one), a change of
/// the centre distance has no tangential part and a rigid turn no normal part; and the spins turn
/// the contact point about the mid-step levers (the gap halfway between the last call and this
/// one). Split along b with the levers of now, a vibration of the normal spring leaks into the
/// shear spring by about half the turn per step: a non-conservative coupling that pumps energy
/// into a spinning bonded pair (docs/physics.md section 11). `closing` is the last gap minus the
/// current one (m). With a == b and closing == 0 the rates are those of f, up to rounding.
template <bool HalfStep = true, class L>
THMC_HD THMC_INLINE ContactFrame<L> mid_step_rates(const ContactFrame<L>& f, const HistoryRotation<L>& r,
                                              const L& closing) noexcept {
  // For a vector x = x_t + x_n b (x_t tangential to b), the part tangential to m, without its
  // component along b, is x_t - q e with e = a - (a.b) b and q = (a . x_t) / (2 (1 + a.b)) + x_n / 2
  // (docs/physics.md section 11); h = 1 / (2 (1 + a.b)).
  using Real = lane::scalar_t<L>;
  ContactFrame<L> m = f;
  const Vec3<L>& b = f.normal;
  const Vec3<L> a = r.normal_sum - b;
  const L h = L(Real(0.5)) * r.tilt_scale;  // 1 / |a + b|^2 = mid_scale^2
  const auto tilted = h > L(0);              // (h = 0: a normal reversed within the step)
  const Vec3<L> e = a - b * dot(a, b);
  // Slip with both levers moved to the mid-step gap (each by closing / 4).
  Vec3<L> slip = f.tangential_velocity + cross(f.mean_angular_velocity, b) * (L(Real(0.5)) * closing);
  L approach = f.approach_rate;
  if constexpr (HalfStep) {
    // Over a half-step host's step the spins turn the contact points about levers along the
    // step's mean normal (a + b) / 2, the mean of the levers l a and l b the torques act on at its
    // two ends: (l_i w_i + l_j w_j) x (a - b) / 2 is added, with
    // l_i w_i + l_j w_j = (l_i + l_j) w_mean + (l_i - l_j) (w_i - w_j) / 2 (its part along b
    // joins the approach rate, x_n below). The centres' chord (x_n - x_(n-1)) / dt is taken to the
    // same measure of the turn by 1 - (|w_mean| dt)^2 / 12, so a rigid rotation makes no slip.
    // About the unit mid-step normal m instead, the spins' slip is 1 / cos(tilt / 2) of the
    // torques' work, and a pair turning about an axis normal to the bond pumps its stiffest
    // modes (docs/physics.md section 11).
    const Vec3<L> spin_sum = f.mean_angular_velocity * (f.lever_i + f.lever_j) +
                             (f.rolling_rate + b * f.twisting_rate) * (L(Real(0.5)) * (f.lever_i - f.lever_j));
    // (The centres' part of f's slip is f.tangential_velocity - (l_i w_i + l_j w_j) x b: its
    // share of arc_scale is taken by the slip and by the turn's lever.)
    const Vec3<L> lever = lane::select(tilted, (a - b) * L(Real(0.5)), lane::zero3<L>()) - b * r.arc_scale;
    const Vec3<L> turn = cross(spin_sum, lever);
    const L turn_normal = dot(turn, b);
    slip += f.tangential_velocity * r.arc_scale + turn - b * turn_normal;
    approach += approach * r.arc_scale + turn_normal;
  }
  const L a_roll = dot(a, f.rolling_rate);
  m.tangential_velocity = slip - e * (dot(a, slip) * h + L(Real(0.5)) * approach);
  m.rolling_rate = f.rolling_rate - e * (a_roll * h + L(Real(0.5)) * f.twisting_rate);
  // Along m: (a + b) . w / |a + b|, |a + b| = 1 / sqrt(h); along b for a reversed normal (h = 0).
  // (Both arms spelled out: computing the tilted rate first and selecting after costs 11
  // instructions per scalar particle update, measured.)
  m.twisting_rate = lane::all(tilted) ? (a_roll + f.twisting_rate / r.tilt_scale) * r.mid_scale
                                      : lane::select(tilted, (a_roll + f.twisting_rate / r.tilt_scale) * r.mid_scale,
                                                     f.twisting_rate);
  if constexpr (HalfStep) {
    // The rates of a half-step host are those of the middle of the step: the increments they make
    // are carried to its end by the second half of the spin about b, as the history is carried by
    // the whole of it (rotate_history). Incremented unrotated, a spring lags the turn by half a
    // step, which feeds a spinning pair's vibration every radian it turns.
    m.tangential_velocity += m.tangential_velocity * r.half_cos_minus_1 + cross(b, m.tangential_velocity) * r.half_sin;
    m.rolling_rate += m.rolling_rate * r.half_cos_minus_1 + cross(b, m.rolling_rate) * r.half_sin;
  }
  return m;
}

/// Carries one tangential history vector into the current frame (see HistoryRotation).
template <class Real>
THMC_HD inline Vec3<Real> carry_tangential(const Vec3<Real>& history, const Vec3<Real>& old_normal,
                                           const ContactFrame<Real>& f, Real dt) noexcept {
  return rotate_history(history_rotation(old_normal, f, dt), history);
}

}  // namespace thmc
