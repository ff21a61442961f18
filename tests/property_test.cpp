// Randomised properties of the contact law, for several compositions, integrated as a host does
// (leapfrog: positions x_n with velocities v_(n-1/2), a few steps per case):
//
//   - finite: valid inputs (thmc::validate, thmc::validate_state) give a valid state and finite
//     forces;
//   - momentum: the force on j is -force_i by construction; the torques balance the couple of the
//     pair of forces about any point, torque_i + torque_j + (x_i - c) x F_i + (x_j - c) x F_j = 0,
//     to rounding;
//   - mirror: the pair stepped with i and j swapped from thmc::mirrored(state) gives the mirrored
//     state and forces: the gap, and so whether the spheres touch, and every code identically (what
//     the law promises), reals to rounding. The steps where everything is bit-identical are counted;
//     THMC_PROPERTY_MIRROR=exact fails on any difference (+0 and -0 compare equal);
//   - split runs: Model::update in place, with the state and kinematics copied as bytes (a
//     restart) part way, gives the same numbers as Model::step;
//   - bonds: a broken bond stays broken with zero bond forces and its record unchanged; a contact
//     never bonded keeps a value-initialised bond slice (apart from fields updated every step, and
//     E_b once update_environment has recorded it); with environment updates, new hydrate
//     properties arrive before a random step, and the properties above still hold;
//   - switched-off parts: without rolling and twisting the state has no such fields and the
//     torques are the shear couple alone; a particle part whose spheres are apart carries no
//     force and keeps no history.
//
// Seeded. THMC_PROPERTY_CASES sets the number of cases over all compositions (default 100000),
// THMC_PROPERTY_SEED the seed; a failure names its case, and THMC_PROPERTY_CASE=k reruns only
// case k of each composition.
#include <thmc/host.hpp>
#include <thmc/law.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

namespace feature = thmc::feature;

constexpr int kCompositions = 6;

long long env_number(const char* name, long long fallback) {
  const char* v = std::getenv(name);
  return v && *v ? static_cast<long long>(std::strtod(v, nullptr)) : fallback;
}

// Fields of the bond slice that the law updates on every call, bonded or not: none (the gap the
// bond's normal spring reads is the frame's, stored beside the normal).
const std::set<std::string> kUpdatedEveryStep = {};

// ---- generic field access ----

template <class T>
using plain_t = std::remove_cv_t<std::remove_reference_t<T>>;

// Calls f(info, a_field, b_field) for every described field of two objects of one type.
template <class Object, class F>
void zip_fields(const Object& a, const Object& b, F&& f) {
  thmc::for_each_field(a, [&](const thmc::FieldInfo& info, const auto& va) {
    using T = plain_t<decltype(va)>;
    const std::ptrdiff_t offset = reinterpret_cast<const unsigned char*>(&va) - reinterpret_cast<const unsigned char*>(&a);
    T vb;
    std::memcpy(static_cast<void*>(&vb), reinterpret_cast<const unsigned char*>(&b) + offset, sizeof vb);
    f(info, va, vb);
  });
}

template <class Real>
bool same(const thmc::Vec3<Real>& a, const thmc::Vec3<Real>& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
template <class T>
bool same(const T& a, const T& b) {
  return a == b;
}

template <class Real>
std::string str(const thmc::Vec3<Real>& v) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return os.str();
}
template <class T>
std::string str(const T& v) {
  std::ostringstream os;
  os.precision(17);
  if constexpr (std::is_enum_v<T>) {
    os << static_cast<long long>(v);
  } else {
    os << v;
  }
  return os.str();
}

// The names of the fields that differ ("" when none), with their values.
template <class Object>
std::string differing_fields(const Object& got, const Object& want, const std::set<std::string>& skip = {}) {
  std::string out;
  zip_fields(got, want, [&](const thmc::FieldInfo& f, const auto& g, const auto& w) {
    if (skip.count(f.name) || same(g, w)) return;
    out += std::string(" ") + f.name + " = " + str(g) + " instead of " + str(w) + ";";
  });
  return out;
}

// Scales of the quantities of one step, by unit, for comparisons to rounding: a field may be the
// small difference of larger terms (a force of the particle and the bond parts nearly cancelling).
template <class Real>
struct Scales {
  Real force = 0, moment = 0, length = 0;
  Real of(const char* unit) const {
    const std::string u = unit;
    if (u == "N") return force;
    if (u == "N m") return moment;
    if (u == "m") return length;
    if (u.empty()) return Real(1);  // the unit normal (codes compare exactly)
    return Real(0);                 // constants: relative to their own size
  }
};

template <class Real>
Real magnitude(const thmc::Vec3<Real>& v) {
  return thmc::norm(v);
}
template <class Real>
Real magnitude(Real v) {
  return std::fabs(v);
}

// As differing_fields, but reals and vectors only beyond `tol` (|got| + |want| + scale of the unit).
template <class Object, class Real>
std::string differing_beyond_rounding(const Object& got, const Object& want, Real tol, const Scales<Real>& scales) {
  std::string out;
  zip_fields(got, want, [&](const thmc::FieldInfo& f, const auto& g, const auto& w) {
    using T = plain_t<decltype(g)>;
    bool ok;
    if constexpr (std::is_floating_point_v<T> || std::is_same_v<T, thmc::Vec3<Real>>) {
      ok = magnitude(g - w) <= tol * (magnitude(g) + magnitude(w) + scales.of(f.unit));
    } else {
      ok = same(g, w);
    }
    if (!ok) out += std::string(" ") + f.name + " = " + str(g) + " instead of " + str(w) + ";";
  });
  return out;
}

template <class Object>
bool all_zero(const Object& s) {
  bool zero = true;
  thmc::for_each_field(s, [&](const thmc::FieldInfo&, const auto& v) {
    using T = plain_t<decltype(v)>;
    zero = zero && same(v, T{});
  });
  return zero;
}

template <class Real>
bool finite(const thmc::Vec3<Real>& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

template <class Real>
std::string forces_differ(const thmc::ContactForces<Real>& got, const thmc::ContactForces<Real>& want) {
  std::string out;
  if (!same(got.force_i, want.force_i)) out += " force_i " + str(got.force_i) + " instead of " + str(want.force_i);
  if (!same(got.bond_force_i, want.bond_force_i))
    out += " bond_force_i " + str(got.bond_force_i) + " instead of " + str(want.bond_force_i);
  if (!same(got.torque_i, want.torque_i)) out += " torque_i " + str(got.torque_i) + " instead of " + str(want.torque_i);
  if (!same(got.torque_j, want.torque_j)) out += " torque_j " + str(got.torque_j) + " instead of " + str(want.torque_j);
  return out;
}

// ---- random inputs ----

struct Random {
  std::mt19937_64 rng;
  explicit Random(std::uint64_t seed, int composition, long long index) {
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(composition), static_cast<std::uint32_t>(index),
                      static_cast<std::uint32_t>(index >> 32)};
    rng.seed(seq);
  }
  double uniform(double lo = 0, double hi = 1) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, uniform()); }
  bool chance(double p) { return uniform() < p; }
  template <class Real>
  thmc::Vec3<Real> ball(double radius) {  // uniform in a ball
    for (;;) {
      const double x = uniform(-1, 1), y = uniform(-1, 1), z = uniform(-1, 1);
      if (x * x + y * y + z * z <= 1) return {Real(x * radius), Real(y * radius), Real(z * radius)};
    }
  }
  template <class Real>
  thmc::Vec3<Real> direction() {
    for (;;) {
      const thmc::Vec3<double> v = ball<double>(1);
      const double n = thmc::norm(v);
      if (n > 0.1) return {Real(v.x / n), Real(v.y / n), Real(v.z / n)};
    }
  }
};

template <class Real>
void randomise(thmc::ParticleParameters<Real>& p, Random& r) {
  p.youngs_modulus = Real(r.log_uniform(1e7, 1e10));
  p.stiffness_ratio = Real(r.uniform(1, 10));
  p.rolling_coefficient = Real(r.uniform(0.01, 1));
  p.crushing_coefficient = Real(r.chance(0.1) ? 0.0 : r.uniform(0, 8));
  p.friction = Real(r.chance(0.1) ? 0.0 : r.uniform(0, 1));
}
template <class Real>
void randomise(thmc::HertzMindlinParameters<Real>& p, Random& r) {
  p.youngs_modulus = Real(r.log_uniform(1e8, 1e11));
  p.poisson_ratio = Real(r.uniform(-0.5, 0.5));
  p.rolling_coefficient = Real(r.uniform(0.01, 1));
  p.crushing_coefficient = Real(r.chance(0.1) ? 0.0 : r.uniform(0, 8));
  p.friction = Real(r.chance(0.1) ? 0.0 : r.uniform(0, 1));
}

// ---- the host: one pair integrated by leapfrog ----

template <class Model, class Real>
struct Host {
  typename Model::State state{};
  thmc::PairKinematics<Real> k{};
  Real mass_i{}, mass_j{}, inertia_i{}, inertia_j{};

  // v_(n+1/2) = v_(n-1/2) + a_n dt, x_(n+1) = x_n + v_(n+1/2) dt.
  void integrate(const thmc::ContactForces<Real>& f, Real dt) {
    k.velocity_i += f.force_i * (dt / mass_i);
    k.velocity_j -= f.force_i * (dt / mass_j);
    k.angular_velocity_i += f.torque_i * (dt / inertia_i);
    k.angular_velocity_j += f.torque_j * (dt / inertia_j);
    k.position_i += k.velocity_i * dt;
    k.position_j += k.velocity_j * dt;
  }
};

template <class Real>
thmc::PairKinematics<Real> swapped(const thmc::PairKinematics<Real>& k) {
  return {k.position_j, k.position_i, k.velocity_j, k.velocity_i, k.angular_velocity_j, k.angular_velocity_i,
          k.radius_j, k.radius_i};
}

template <class Model, class Real>
Host<Model, Real> swapped(const Host<Model, Real>& h) {
  Host<Model, Real> s;
  s.state = thmc::mirrored(h.state);
  s.k = swapped(h.k);
  s.mass_i = h.mass_j;
  s.mass_j = h.mass_i;
  s.inertia_i = h.inertia_j;
  s.inertia_j = h.inertia_i;
  return s;
}

template <class Model>
const typename Model::bond_part::State& bond_slice(const typename Model::State& s) {
  return s;
}
template <class Model>
const typename Model::particle_part::State& particle_slice(const typename Model::State& s) {
  return s;
}

template <class Model>
std::string bond_status(const typename Model::State& s) {
  if constexpr (Model::has_bond) {
    return str(s.bond_status);
  } else {
    (void)s;
    return "-";
  }
}

struct Counts {
  long long cases = 0, steps = 0, bonded_steps = 0, breaks = 0, broken_steps = 0, overlapping_steps = 0,
            separated_steps = 0, sliding = 0, environment_updates = 0, mirror_identical = 0;
};

// One random case: returns "" or what failed.
template <class Model>
std::string run_case(Random& r, Counts& counts, bool exact_mirror) {
  using Real = plain_t<decltype(std::declval<typename Model::State>().normal.x)>;
  using V = thmc::Vec3<Real>;
  const Real eps = std::numeric_limits<Real>::epsilon();

  typename Model::Parameters params{};
  randomise(params.particle, r);
  const Real poisson_ratio = Real(r.uniform(-0.9, 0.5));  // drawn for every model: the same random sequence
  if constexpr (Model::has_bond) params.bond.poisson_ratio = poisson_ratio;
  try {
    thmc::validate(params);
  } catch (const std::exception& e) {
    return std::string("generated invalid parameters: ") + e.what();
  }

  // Radii up to 1:100 (a quarter equal), a gap or an overlap, density of sand to steel.
  Host<Model, Real> a;
  const double ri = r.log_uniform(2e-5, 5e-4);
  const double rj = r.chance(0.25) ? ri : ri * r.log_uniform(0.01, 100);
  const double rmin = std::fmin(ri, rj);
  const double gap = rmin * (r.chance(0.6) ? -r.log_uniform(1e-5, 0.05) : r.uniform(0, 0.06));
  a.k.radius_i = Real(ri);
  a.k.radius_j = Real(rj);
  a.k.position_i = r.ball<Real>(1e-3);
  a.k.position_j = a.k.position_i + r.direction<Real>() * Real(ri + rj + gap);
  const double density = r.uniform(2000, 8000);
  const auto mass = [&](double radius) { return density * 4.18879020478639 * radius * radius * radius; };
  a.mass_i = Real(mass(ri));
  a.mass_j = Real(mass(rj));
  a.inertia_i = Real(0.4 * mass(ri) * ri * ri);
  a.inertia_j = Real(0.4 * mass(rj) * rj * rj);

  // A bond (weak ones break within the case), maybe formed after a first unbonded step.
  bool bond = false;
  typename Model::bond_part::Properties props{};
  Real youngs = Real(0);
  if constexpr (Model::has_bond) {
    bond = r.chance(0.7);
    const double kn = r.log_uniform(1e3, 1e8), w = 2 * rmin;
    const double tensile = kn * rmin * r.log_uniform(1e-6, 1e-1);
    props = {Real(kn), Real(kn * w * w * r.uniform(0.01, 0.3)), Real(tensile), Real(tensile * r.log_uniform(1, 100)),
             Real(rmin * r.uniform(0.1, 1))};
    youngs = Real(r.log_uniform(1e7, 1e10));
  }
  const bool bond_later = bond && r.chance(0.2);
  if constexpr (Model::has_bond) {
    if (bond && !bond_later) a.state = Model::create_bond(a.state, props, youngs);
  }

  // dt: a fraction of the critical step of the stiffest state this case can reach.
  typename Model::State stiff_state = a.state;
  if constexpr (Model::has_bond) {
    if (bond) stiff_state = Model::create_bond(stiff_state, props, youngs);
  }
  const Real dt_crit = thmc::pair_critical_time_step(
      Model::stiffness(params, stiff_state, a.k.radius_i, a.k.radius_j, Real(-0.05 * rmin)),
      {a.mass_i, a.inertia_i, Real(ri)}, {a.mass_j, a.inertia_j, Real(rj)});
  const Real dt = dt_crit * Real(r.log_uniform(0.01, 1));
  // Relative motion per step up to 1 % of the smaller radius (so contacts open, close and slide),
  // at speeds a grain can have (at most 1e3 m/s: inside the physical range of m/s, thmc::unit_ranges).
  const double v = std::fmin(r.log_uniform(1e-6, 1e-2) * rmin / double(dt), 1e3);
  a.k.velocity_i = r.ball<Real>(v);
  a.k.velocity_j = r.ball<Real>(v);
  a.k.angular_velocity_i = r.ball<Real>(v / ri);
  a.k.angular_velocity_j = r.ball<Real>(v / rj);

  const int steps = 4 + static_cast<int>(r.uniform(0, 9));
  // With environment updates: new hydrate properties before one step (T, P or w changed).
  const int environment_step = Model::has_environment_updates && r.chance(0.5) ? static_cast<int>(r.uniform(0, steps)) : -1;
  typename Model::bond_part::Environment hydrate{};
  if constexpr (Model::has_environment_updates) {
    hydrate.youngs_modulus = Real(r.log_uniform(1e7, 1e10));
    hydrate.tensile_strength = Real(r.log_uniform(1e4, 1e7));
    hydrate.compressive_strength = Real(double(hydrate.tensile_strength) * r.log_uniform(1, 100));
  }
  const bool zero_first = r.chance(0.3);  // an initial force evaluation with dt = 0
  const int restart = 1 + static_cast<int>(r.uniform(0, steps - 1));
  const V centre = a.k.position_i + r.ball<Real>(2 * (ri + rj));

  Host<Model, Real> s = a;           // in place, restarted from bytes at step `restart`
  const typename Model::State fresh{};
  ++counts.cases;

  for (int n = 0; n < steps; ++n) {
    if constexpr (Model::has_bond) {
      if (bond_later && n == 1) {
        a.state = Model::create_bond(a.state, props, youngs);
        s.state = Model::create_bond(s.state, props, youngs);
      }
    }
    if constexpr (Model::has_environment_updates) {
      if (n == environment_step) {
        a.state = Model::update_environment(a.state, hydrate);
        s.state = Model::update_environment(s.state, hydrate);
        ++counts.environment_updates;
      }
    }
    std::ostringstream where;
    where << "step " << n << " of " << steps << " (dt " << dt << ", r_i " << ri << ", r_j " << rj << ", gap "
          << thmc::surface_gap(a.k.position_i, a.k.position_j, a.k.radius_i, a.k.radius_j) << ", bond status "
          << bond_status<Model>(a.state) << "): ";
    const auto fail = [&](const std::string& what) { return where.str() + what; };
    const Real step_dt = zero_first && n == 0 ? Real(0) : dt;
    try {
      thmc::validate(a.k);
      thmc::validate_state(a.state);
    } catch (const std::exception& e) {
      return fail(std::string("the integration produced invalid input: ") + e.what());
    }
    const typename Model::State before = a.state;
    const auto ra = thmc::checked_step<Model>(params, a.state, a.k, step_dt, n);
    const auto unchecked = Model::step(params, a.state, a.k, step_dt, n);
    if (!forces_differ(unchecked.forces, ra.forces).empty() || !differing_fields(unchecked.state, ra.state).empty())
      return fail("checked_step and step differ");
    const Host<Model, Real> m = swapped(a);  // the same pair with i and j swapped
    const auto rm = Model::step(params, m.state, m.k, step_dt, n);
    if (n == restart) {  // a restart: state and kinematics through bytes
      Host<Model, Real> copy;
      std::memcpy(static_cast<void*>(&copy), static_cast<const void*>(&s), sizeof copy);
      s = copy;
    }
    const thmc::ContactForces<Real> fs = Model::update(params, s.state, s.k, step_dt, n);
    const thmc::ContactForces<Real>& f = ra.forces;
    ++counts.steps;

    // Finite.
    try {
      thmc::validate_state(ra.state);
    } catch (const std::exception& e) {
      return fail(std::string("invalid state after the step: ") + e.what());
    }
    if (!finite(f.force_i) || !finite(f.bond_force_i) || !finite(f.torque_i) || !finite(f.torque_j))
      return fail("non-finite forces " + str(f.force_i) + " " + str(f.torque_i) + " " + str(f.torque_j));

    // Torque balance about `centre` (the force on j is -force_i).
    const V arm_i = a.k.position_i - centre, arm_j = a.k.position_j - centre;
    const V residual = f.torque_i + f.torque_j + cross(arm_i, f.force_i) - cross(arm_j, f.force_i);
    // (force_i is the sum of the particle and bond parts, which may nearly cancel)
    const Real scale = thmc::norm(f.torque_i) + thmc::norm(f.torque_j) +
                       (thmc::norm(arm_i) + thmc::norm(arm_j)) *
                           (thmc::norm(f.force_i - f.bond_force_i) + thmc::norm(f.bond_force_i));
    if (!(thmc::norm(residual) <= Real(64) * eps * scale))
      return fail("torques do not balance: residual " + str(residual) + ", scale " + str(scale));

    // Mirror: forces, state and (below) kinematics of the swapped pair.
    const thmc::ContactForces<Real> mirrored_forces{-f.force_i, -f.bond_force_i, f.torque_j, f.torque_i};
    const typename Model::State mirrored_state = thmc::mirrored(ra.state);
    const std::string mirror_exact =
        forces_differ(rm.forces, mirrored_forces) + differing_fields(rm.state, mirrored_state);
    counts.mirror_identical += mirror_exact.empty();
    if (!mirror_exact.empty()) {
      if (exact_mirror) return fail("swapped pair, not bit-identical:" + mirror_exact);
      Scales<Real> scales;
      scales.length = a.k.radius_i + a.k.radius_j;
      scales.force = thmc::norm(f.force_i - f.bond_force_i) + thmc::norm(f.bond_force_i);
      thmc::for_each_field(ra.state, [&](const thmc::FieldInfo& info, const auto& value) {
        using T = plain_t<decltype(value)>;
        if constexpr (std::is_floating_point_v<T> || std::is_same_v<T, V>) {
          if (std::string(info.unit) == "N") scales.force += magnitude(value);
        }
      });
      scales.moment = thmc::norm(f.torque_i) + thmc::norm(f.torque_j) + scales.force * scales.length;
      const Real tol = Real(64) * eps;
      std::string mirror;
      const auto near = [&](const char* name, const V& g, const V& w, Real scale) {
        if (!(thmc::norm(g - w) <= tol * (thmc::norm(g) + thmc::norm(w) + scale)))
          mirror += std::string(" ") + name + " " + str(g) + " instead of " + str(w);
      };
      near("force_i", rm.forces.force_i, mirrored_forces.force_i, scales.force);
      near("bond_force_i", rm.forces.bond_force_i, mirrored_forces.bond_force_i, scales.force);
      near("torque_i", rm.forces.torque_i, mirrored_forces.torque_i, scales.moment);
      near("torque_j", rm.forces.torque_j, mirrored_forces.torque_j, scales.moment);
      mirror += differing_beyond_rounding(rm.state, mirrored_state, tol, scales);
      if (!mirror.empty()) return fail("swapped pair:" + mirror);
    }
    const thmc::ContactFrame<Real> frame_a = thmc::contact_frame(a.k), frame_m = thmc::contact_frame(m.k);
    if (!(frame_a.gap == frame_m.gap)) return fail("swapped pair, the gap differs: " + str(frame_m.gap));

    // Split run, in place.
    const std::string split_forces = forces_differ(fs, f);
    if (!split_forces.empty()) return fail("update() in place, forces:" + split_forces);
    const std::string split_state = differing_fields(s.state, ra.state);
    if (!split_state.empty()) return fail("update() in place, state:" + split_state);

    // The bond part.
    if constexpr (Model::has_bond) {
      const auto& b0 = before;
      const auto& b1 = ra.state;
      if (b0.bond_status == thmc::BondStatus::none) {
        if (b1.bond_status != thmc::BondStatus::none) return fail("a bond formed by itself");
        // The step leaves it as it was: value-initialised, unless update_environment recorded E_b.
        const std::string changed = differing_fields(bond_slice<Model>(b1), bond_slice<Model>(b0), kUpdatedEveryStep);
        if (!changed.empty()) return fail("never-bonded contact, the step changed its bond slice:" + changed);
        if (environment_step < 0 || n < environment_step) {
          const std::string unset = differing_fields(bond_slice<Model>(b1), bond_slice<Model>(fresh), kUpdatedEveryStep);
          if (!unset.empty()) return fail("never-bonded contact, bond slice not value-initialised:" + unset);
        }
      } else if (b0.bond_status == thmc::BondStatus::broken) {
        ++counts.broken_steps;
        if (b1.bond_status != thmc::BondStatus::broken) return fail("a broken bond re-formed");
        const std::string changed = differing_fields(bond_slice<Model>(b1), bond_slice<Model>(b0), kUpdatedEveryStep);
        if (!changed.empty()) return fail("broken bond, record or forces changed:" + changed);
      } else {
        ++counts.bonded_steps;
        if (b1.bond_status == thmc::BondStatus::none) return fail("an intact bond became 'none'");
        if (b1.bond_status == thmc::BondStatus::broken) {
          ++counts.breaks;
          if (b1.breakage_step != n) return fail("breakage step " + str(b1.breakage_step));
        }
      }
      if (b1.bond_status != thmc::BondStatus::intact) {
        if (!same(f.bond_force_i, V{})) return fail("bond force without an intact bond " + str(f.bond_force_i));
        if (b1.bond_normal_force != Real(0) || !same(b1.bond_shear_force, V{}))
          return fail("bond forces kept without an intact bond");
      }
    } else {
      if (!same(f.bond_force_i, V{})) return fail("bond force without a bond part " + str(f.bond_force_i));
    }

    // Switched-off parts: no rolling or twisting moments, the torques are the shear couple.
    if constexpr (!Model::has_rolling && !Model::has_twisting) {
      const thmc::ContactFrame<Real> frame = thmc::contact_frame(a.k);
      const V skew = f.torque_i * frame.lever_j - f.torque_j * frame.lever_i;
      const Real size = thmc::norm(f.torque_i) * frame.lever_j + thmc::norm(f.torque_j) * frame.lever_i;
      if (!(thmc::norm(skew) <= Real(16) * eps * size)) return fail("a moment without rolling or twisting " + str(skew));
      if (std::fabs(dot(f.torque_i, frame.normal)) > Real(16) * eps * thmc::norm(f.torque_i))
        return fail("a twisting torque without twisting");
    }
    // A particle part whose spheres are apart carries no force and keeps no history.
    if (thmc::surface_gap(a.k.position_i, a.k.position_j, a.k.radius_i, a.k.radius_j) >= Real(0)) {
      ++counts.separated_steps;
      if (!same(f.force_i, f.bond_force_i)) return fail("particle force across a gap " + str(f.force_i - f.bond_force_i));
      if (!all_zero(particle_slice<Model>(ra.state))) return fail("particle history kept across a gap");
    } else {
      ++counts.overlapping_steps;
      const Real fs_p = thmc::norm(particle_slice<Model>(ra.state).particle_shear_force);
      const Real fn_p = -dot(f.force_i - f.bond_force_i, thmc::contact_frame(a.k).normal);
      counts.sliding += fs_p > Real(0) && fs_p >= params.particle.friction * fn_p * Real(1 - 1e-3);
    }

    // Advance the three hosts; the swapped one must stay the swapped pair, identically.
    a.state = ra.state;
    a.integrate(f, dt);
    s.integrate(fs, dt);
    const std::string split_kin = differing_fields(s.k, a.k);
    if (!split_kin.empty()) return fail("update() in place, kinematics after the step:" + split_kin);
  }
  return "";
}

// ---- compositions ----

using Plain = thmc::ContactModel<double, 0>;
using ParticleOnly = thmc::ContactModel<double, feature::particle_only>;
using Full = thmc::ContactModel<double, feature::full>;
using All = thmc::ContactModel<double, feature::all>;
using HertzFull = thmc::ContactModel<double, feature::full, thmc::HertzMindlinParticle>;
using FullFloat = thmc::ContactModel<float, feature::full>;

template <class Model>
class Property : public ::testing::Test {};
using Compositions = ::testing::Types<Plain, ParticleOnly, Full, All, HertzFull, FullFloat>;
struct CompositionName {
  template <class T>
  static std::string GetName(int i) {
    static const char* names[] = {"Plain", "ParticleOnly", "Full", "All", "HertzFull", "FullFloat"};
    return names[i];
  }
};
TYPED_TEST_SUITE(Property, Compositions, CompositionName);

template <class Model>
int composition_index() {
  if (std::is_same_v<Model, Plain>) return 0;
  if (std::is_same_v<Model, ParticleOnly>) return 1;
  if (std::is_same_v<Model, Full>) return 2;
  if (std::is_same_v<Model, All>) return 3;
  if (std::is_same_v<Model, HertzFull>) return 4;
  return 5;
}

TYPED_TEST(Property, SwitchedOffPartsHaveNoFields) {
  using Model = TypeParam;
  typename Model::State s{};
  bool rolling = false, twisting = false, bond = false;
  thmc::for_each_field(s, [&](const thmc::FieldInfo& f, const auto&) {
    const std::string name = f.name;
    rolling = rolling || name.find("rolling_moment") != std::string::npos;
    twisting = twisting || name.find("twisting_moment") != std::string::npos;
    bond = bond || name.find("bond") != std::string::npos;
  });
  EXPECT_EQ(rolling, Model::has_rolling);
  EXPECT_EQ(twisting, Model::has_twisting);
  EXPECT_EQ(bond, Model::has_bond);
}

TYPED_TEST(Property, RandomPairsIntegratedByAHost) {
  using Model = TypeParam;
  const long long total = env_number("THMC_PROPERTY_CASES", 100000);
  const long long cases = (total + kCompositions - 1) / kCompositions;
  const auto seed = static_cast<std::uint64_t>(env_number("THMC_PROPERTY_SEED", 20261216));
  const long long only = env_number("THMC_PROPERTY_CASE", -1);
  const char* mirror_mode = std::getenv("THMC_PROPERTY_MIRROR");
  const bool exact_mirror = mirror_mode && std::string(mirror_mode) == "exact";
  Counts counts;
  for (long long c = only >= 0 ? only : 0; c < (only >= 0 ? only + 1 : cases); ++c) {
    Random r(seed, composition_index<Model>(), c);
    const std::string failure = run_case<Model>(r, counts, exact_mirror);
    if (!failure.empty()) {
      ADD_FAILURE() << "case " << c << " (THMC_PROPERTY_SEED=" << seed << " THMC_PROPERTY_CASE=" << c
                    << "): " << failure;
      break;
    }
  }
  std::printf("[ measured ] %lld cases, %lld steps: %lld overlapping, %lld separated, %lld sliding, %lld bonded, "
              "%lld breaks, %lld after breaking, %lld environment updates; mirror bit-identical in %lld steps\n",
              counts.cases, counts.steps, counts.overlapping_steps, counts.separated_steps, counts.sliding,
              counts.bonded_steps, counts.breaks, counts.broken_steps, counts.environment_updates,
              counts.mirror_identical);
  // The cases reach every regime the properties speak of.
  if (only < 0 && cases >= 1000) {
    EXPECT_GT(counts.overlapping_steps, counts.steps / 10);
    EXPECT_GT(counts.separated_steps, counts.steps / 10);
    EXPECT_GT(counts.sliding, counts.steps / 1000);
    if (Model::has_bond) {
      EXPECT_GT(counts.bonded_steps, counts.steps / 10);
      EXPECT_GT(counts.breaks, counts.cases / 20);
      EXPECT_GT(counts.broken_steps, counts.steps / 20);
    }
    if (Model::has_environment_updates) {
      EXPECT_GT(counts.environment_updates, counts.cases / 4);
    }
  }
}

}  // namespace
