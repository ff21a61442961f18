// Shared pieces of the contact-law targets: the compositions under test, and decoding their
// parameters, kinematics and states from the fuzz input.
#pragma once

#include <cstring>
#include <thmc/bond.hpp>
#include <type_traits>
#include <vector>

#include "fuzz_common.hpp"

namespace fuzz {

/// The compositions under test, numbered for the input's selector byte.
using FullD = thmc::ContactModel<double, thmc::feature::full>;
using AllD = thmc::ContactModel<double, thmc::feature::all>;
using ParticleOnlyD = thmc::ContactModel<double, thmc::feature::particle_only>;
using PlainParticleD = thmc::ContactModel<double, 0u>;
using BondOnlyD = thmc::ContactModel<double, thmc::feature::bond>;
using HertzFullD = thmc::ContactModel<double, thmc::feature::full, thmc::HertzMindlinParticle>;
using HertzParticleD = thmc::ContactModel<double, thmc::feature::particle_only, thmc::HertzMindlinParticle>;
using FullF = thmc::ContactModel<float, thmc::feature::full>;
using AllF = thmc::ContactModel<float, thmc::feature::all>;
using ParticleOnlyF = thmc::ContactModel<float, thmc::feature::particle_only>;
using HertzFullF = thmc::ContactModel<float, thmc::feature::full, thmc::HertzMindlinParticle>;

/// Calls f(Model{}) for the composition numbered `which` (mod 11).
template <class F>
void with_model(unsigned which, F&& f) {
  switch (which % 11) {
    case 0:
      f(FullD{});
      break;
    case 1:
      f(AllD{});
      break;
    case 2:
      f(ParticleOnlyD{});
      break;
    case 3:
      f(PlainParticleD{});
      break;
    case 4:
      f(BondOnlyD{});
      break;
    case 5:
      f(HertzFullD{});
      break;
    case 6:
      f(HertzParticleD{});
      break;
    case 7:
      f(FullF{});
      break;
    case 8:
      f(AllF{});
      break;
    case 9:
      f(ParticleOnlyF{});
      break;
    default:
      f(HertzFullF{});
      break;
  }
}

template <class Model>
using real_of = std::remove_cv_t<std::remove_reference_t<decltype(typename Model::State{}.normal.x)>>;

/// Draws one value per parameter: `valid` keeps each inside its table's range, otherwise any value.
template <class Params, class Real>
void draw_table(Input& in, Params& p, bool valid) {
  for (const auto& e : thmc::parameter_table<Params>()) {
    const double lo = double(e.range.lo), hi = std::isinf(double(e.range.hi)) ? 0.0 : double(e.range.hi);
    double v;
    if (std::isinf(double(e.range.hi))) {  // unbounded above: a scale around the default
      const double d = double(p.*(e.member));
      const double scale = d > 0 ? d : 1.0;
      v = valid ? in.within(scale * 1e-3, scale * 1e3) : in.real(scale * 1e-3, scale * 1e3);
      if (valid && e.range.lo_open && !(v > lo)) v = scale;
      if (valid && !e.range.lo_open && !(v >= lo)) v = scale;
    } else {
      v = valid ? in.within(lo, hi) : in.real(lo, hi);
      if (valid && !e.range.contains(Real(v))) v = double(p.*(e.member));
    }
    // valid: inside the unit's physical range too (thmc::unit_ranges)
    if (valid && !thmc::in_unit_range(std::fabs(v), thmc::unit_range(e.unit))) v = double(p.*(e.member));
    p.*(e.member) = to_real<Real>(v);
  }
}

template <class Model>
typename Model::Parameters draw_parameters(Input& in, bool valid) {
  using Real = real_of<Model>;
  typename Model::Parameters p{};
  draw_table<std::remove_reference_t<decltype(p.particle)>, Real>(in, p.particle, valid);
  if constexpr (Model::has_bond) draw_table<std::remove_reference_t<decltype(p.bond)>, Real>(in, p.bond, valid);
  return p;
}

/// A 3-vector: each component in [-scale, scale] (or anything when not valid).
template <class Real>
thmc::Vec3<Real> draw_vec(Input& in, double scale, bool valid) {
  auto c = [&] { return to_real<Real>(valid ? in.within(-scale, scale) : in.real(-scale, scale)); };
  const Real x = c(), y = c(), z = c();
  return {x, y, z};
}

/// Kinematics of a pair of sand grains near contact (or anything when not valid).
template <class Real>
thmc::PairKinematics<Real> draw_kinematics(Input& in, bool valid) {
  thmc::PairKinematics<Real> k{};
  auto radius = [&] { return to_real<Real>(valid ? in.within(2e-5, 1e-3) : in.real(2e-5, 1e-3)); };
  k.radius_i = radius();
  k.radius_j = radius();
  k.position_i = draw_vec<Real>(in, 1e-3, valid);
  // j near contact with i: direction and centre distance (r_i + r_j) (1 + s), s in [-0.3, 0.3]
  thmc::Vec3<Real> dir = draw_vec<Real>(in, 1.0, valid);
  const Real len = thmc::norm(dir);
  if (valid && !(len > Real(1e-3)))
    dir = thmc::Vec3<Real>{Real(1), Real(0), Real(0)};
  else if (valid)
    dir = dir * (Real(1) / len);
  const double s = valid ? in.within(-0.3, 0.3) : in.real(-0.3, 0.3);
  k.position_j = k.position_i + dir * to_real<Real>(double(k.radius_i + k.radius_j) * (1.0 + s));
  k.velocity_i = draw_vec<Real>(in, 1.0, valid);
  k.velocity_j = draw_vec<Real>(in, 1.0, valid);
  k.angular_velocity_i = draw_vec<Real>(in, 1e3, valid);
  k.angular_velocity_j = draw_vec<Real>(in, 1e3, valid);
  return k;
}

/// The state's bytes taken verbatim from the input (zeros past its end).
template <class State>
State draw_state_bytes(Input& in) {
  static_assert(std::is_trivially_copyable_v<State>, "states are plain values");
  unsigned char bytes[sizeof(State)];
  for (unsigned char& b : bytes) b = in.byte();
  State s;
  std::memcpy(&s, bytes, sizeof s);
  return s;
}

/// Every described field of a state finite and every code in range (what validate_state checks),
/// checked here without the library, for the results of a step.
template <class State>
void expect_valid_state(const char* function, const State& s) {
  thmc::for_each_field(s, [function](const thmc::FieldInfo& f, const auto& v) {
    using V = std::remove_cv_t<std::remove_reference_t<decltype(v)>>;
    if constexpr (std::is_floating_point_v<V>) {
      if (!std::isfinite(v)) fail(function, f.name, v);
    } else if constexpr (std::is_enum_v<V>) {
      const long long code = static_cast<long long>(v);
      if (code < 0 || code >= f.codes) fail(function, f.name, code);
    } else if constexpr (!std::is_integral_v<V>) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) fail(function, f.name);
    }
  });
}

/// Whether a state passes validate_state (each field in its physical range, thmc::unit_ranges).
template <class State>
bool in_physical_range(const State& s) {
  return thmc::detail::fields_valid(s);  // validate_state's test, without the throw
}

/// The bits of every described field, in order (NaN-safe, padding-free comparison of states).
template <class Object>
std::vector<unsigned long long> field_bits(const Object& s) {
  std::vector<unsigned long long> bits;
  auto add = [&bits](const auto& x) {
    unsigned long long b = 0;
    std::memcpy(&b, &x, sizeof x < sizeof b ? sizeof x : sizeof b);
    bits.push_back(b);
  };
  thmc::for_each_field(s, [&add](const thmc::FieldInfo&, const auto& v) {
    using V = std::remove_cv_t<std::remove_reference_t<decltype(v)>>;
    if constexpr (std::is_floating_point_v<V> || std::is_enum_v<V> || std::is_integral_v<V>) {
      add(v);
    } else {
      add(v.x);
      add(v.y);
      add(v.z);
    }
  });
  return bits;
}

/// Prints every field of a described struct (FUZZ_TRACE=1), for reproducing a finding.
template <class Object>
void print_fields(const char* title, const Object& s) {
  if (!tracing()) return;
  std::fprintf(stderr, "---- %s\n", title);
  thmc::for_each_field(s, [](const thmc::FieldInfo& f, const auto& v) {
    using V = std::remove_cv_t<std::remove_reference_t<decltype(v)>>;
    if constexpr (std::is_floating_point_v<V>) {
      std::fprintf(stderr, "  %s = %.17g\n", f.name, double(v));
    } else if constexpr (std::is_enum_v<V> || std::is_integral_v<V>) {
      std::fprintf(stderr, "  %s = %lld\n", f.name, static_cast<long long>(v));
    } else {
      std::fprintf(stderr, "  %s = {%.17g, %.17g, %.17g}\n", f.name, double(v.x), double(v.y), double(v.z));
    }
  });
}

template <class Real>
void expect_finite_forces(const char* function, const thmc::ContactForces<Real>& f) {
  auto v = [function](const char* name, const thmc::Vec3<Real>& x) {
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) fail(function, name);
  };
  v("force_i", f.force_i);
  v("bond_force_i", f.bond_force_i);
  v("torque_i", f.torque_i);
  v("torque_j", f.torque_j);
}

}  // namespace fuzz
