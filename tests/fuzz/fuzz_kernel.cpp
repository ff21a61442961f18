// libFuzzer target: the contact kernel (Model::step / Model::update) from a state with arbitrary
// contents that passed thmc::validate_state, with validated parameters and kinematics, for every
// composition under test (linear and Hertz-Mindlin grains, with and without the bond, double and
// float). The state is either the input's bytes verbatim or a physical state (fresh, or bonded
// at formation) with some fields replaced by arbitrary values. Every input that passes the
// library's checks lies in the physical range of its fields (thmc::unit_ranges): for a few steps
// the forces, the stiffness and the new state must be finite, for as long as the state stays in
// that range.
#include <thmc/bond.hpp>

#include "fuzz_models.hpp"

namespace {

/// Overwrites some fields of s with values from the input (arbitrary bits, specials or scaled).
template <class State>
void patch_fields(fuzz::Input& in, State& s) {
  thmc::for_each_field(s, [&in](const thmc::FieldInfo& f, auto& v) {
    using V = std::remove_cv_t<std::remove_reference_t<decltype(v)>>;
    if (in.choice(4) != 0) return;  // keep most fields
    if constexpr (std::is_floating_point_v<V>) {
      v = fuzz::to_real<V>(in.real(-1e3, 1e3));
    } else if constexpr (std::is_enum_v<V>) {
      v = static_cast<V>(in.choice(unsigned(f.codes) + 1));
    } else if constexpr (std::is_integral_v<V>) {
      v = static_cast<V>(in.bits64());
    } else {
      using R = std::remove_cv_t<decltype(v.x)>;
      v.x = fuzz::to_real<R>(in.real(-1.0, 1.0));
      v.y = fuzz::to_real<R>(in.real(-1.0, 1.0));
      v.z = fuzz::to_real<R>(in.real(-1.0, 1.0));
    }
  });
}

template <class Model>
typename Model::State physical_state(fuzz::Input& in, const thmc::PairKinematics<fuzz::real_of<Model>>& k) {
  using Real = fuzz::real_of<Model>;
  typename Model::State s{};
  if constexpr (Model::has_bond) {
    if (in.choice(2) == 0) {
      thmc::BondParameters<Real> bond{};
      bond.radius_multiplier = fuzz::to_real<Real>(in.within(0.05, 1.0));
      thmc::HydrateOptions<Real> options{};
      options.normalisation = static_cast<thmc::Normalisation>(in.choice(3));
      const thmc::Environment<Real> env{fuzz::to_real<Real>(in.within(260.0, 300.0)),
                                        fuzz::to_real<Real>(in.within(1e6, 3e7)),
                                        fuzz::to_real<Real>(in.within(0.0, 10.0))};
      const auto hydrate = thmc::hydrate_properties(env, options);
      const Real gap = thmc::surface_gap(k.position_i, k.position_j, k.radius_i, k.radius_j);
      if (hydrate.youngs_modulus > Real(0) && k.radius_i + k.radius_j + gap > Real(0))
        s = Model::create_bond(s, thmc::bond_properties(k.radius_i, k.radius_j, gap, bond, hydrate),
                               hydrate.youngs_modulus);
    }
  }
  return s;
}

/// Takes kinematics and parameters of sand grains to the edges of their physical range (a field
/// scaled by up to 1e8 either way or set to its unit's bound); what then fails the library's
/// checks is not stepped.
template <class Model, class Real>
void to_the_edges(fuzz::Input& in, typename Model::Parameters& params, thmc::PairKinematics<Real>& kin) {
  const auto scale = [&in](auto& v, const char* unit) {
    const double limit = thmc::unit_range(unit).limit, floor = thmc::unit_range(unit).floor;
    switch (in.choice(4)) {
      case 0: v = v * Real(std::pow(10.0, in.within(-8, 8))); break;
      case 1: v = v * Real(limit / (std::fabs(double(v)) > 0 ? std::fabs(double(v)) : 1.0)); break;
      case 2: if (floor > 0) v = Real(floor); break;
      default: break;
    }
  };
  thmc::for_each_field(kin, [&](const thmc::FieldInfo& f, auto& v) {
    if (in.choice(3) != 0) return;
    if constexpr (std::is_floating_point_v<std::remove_reference_t<decltype(v)>>) {
      scale(v, f.unit);
    } else {
      scale(v.x, f.unit), scale(v.y, f.unit), scale(v.z, f.unit);
    }
  });
  const auto edge_table = [&](auto& p) {
    for (const auto& e : thmc::parameter_table<std::remove_reference_t<decltype(p)>>())
      if (in.choice(4) == 0) scale(p.*(e.member), e.unit);
  };
  edge_table(params.particle);
  if constexpr (Model::has_bond) edge_table(params.bond);
}

template <class Model>
void run(fuzz::Input& in) {
  using Real = fuzz::real_of<Model>;
  using State = typename Model::State;
  auto params = fuzz::draw_parameters<Model>(in, /*valid=*/true);
  thmc::PairKinematics<Real> kin = fuzz::draw_kinematics<Real>(in, /*valid=*/true);
  try {
    thmc::validate(params);
    thmc::validate(kin);
  } catch (const thmc::invalid_argument& e) {
    std::fprintf(stderr, "%s\n", e.what());
    fuzz::fail("fuzz_kernel", "drawn parameters or kinematics not valid");
  }
  const bool edges = in.choice(4) == 0;
  if (edges) {
    to_the_edges<Model>(in, params, kin);
    try {
      thmc::validate(params);
      thmc::validate(kin);
    } catch (const thmc::invalid_argument&) {
      return;  // outside the physical range: not an input the guarantee covers
    }
  }
  State state{};
  if (in.choice(2) == 0) {
    state = fuzz::draw_state_bytes<State>(in);
  } else {
    state = physical_state<Model>(in, kin);
    patch_fields(in, state);
  }
  try {
    thmc::validate_state(state);
  } catch (const thmc::invalid_argument&) {
    return;  // not a state the kernel is given
  }
  fuzz::print_fields("kinematics", kin);
  fuzz::print_fields("state", state);
  const unsigned steps = 1 + in.choice(4);
  std::int64_t step_index = std::int64_t(in.bits32());
  for (unsigned n = 0; n < steps; ++n) {
    const Real dt = n == 0 && in.choice(4) == 0 ? Real(0)
                    : edges && in.choice(2) == 0 ? fuzz::to_real<Real>(std::pow(10.0, in.within(-15, 0)))
                                                 : fuzz::to_real<Real>(in.within(1e-9, 1e-6));
    if constexpr (Model::has_environment_updates) {
      if (in.choice(4) == 0) {
        thmc::HydrateOptions<Real> options{};
        const thmc::Environment<Real> env{fuzz::to_real<Real>(in.within(250.0, 300.0)),
                                          fuzz::to_real<Real>(in.within(1e5, 3e7)),
                                          fuzz::to_real<Real>(in.within(0.0, 26.4))};
        state = Model::update_environment(state, thmc::hydrate_properties(env, options));
        fuzz::expect_valid_state("update_environment", state);
        if (!fuzz::in_physical_range(state)) return;  // left the range the guarantee covers
      }
    }
    const auto r = Model::step(params, state, kin, dt, step_index);
    State in_place = state;
    const auto forces = Model::update(params, in_place, kin, dt, step_index);
    if (std::memcmp(&forces, &r.forces, sizeof forces) != 0 || fuzz::field_bits(in_place) != fuzz::field_bits(r.state))
      fuzz::fail("update", "differs from step()");
    fuzz::expect_finite_forces("step", r.forces);
    fuzz::expect_valid_state("step", r.state);
    const auto k = Model::stiffness(params, r.state, kin.radius_i, kin.radius_j,
                                    thmc::surface_gap(kin.position_i, kin.position_j, kin.radius_i, kin.radius_j));
    fuzz::expect_finite("stiffness", "normal", k.normal);
    fuzz::expect_finite("stiffness", "shear", k.shear);
    fuzz::expect_finite("stiffness", "rolling", k.rolling);
    fuzz::expect_finite("stiffness", "twisting", k.twisting);
    // A state at the edge of the physical range can step beyond it (a stored force of 1e12 N
    // grows); the guarantee covers only inputs inside it, so the case ends there.
    if (!fuzz::in_physical_range(r.state)) return;
    state = r.state;
    ++step_index;
    // the spheres move on with their velocities (leapfrog)
    kin.position_i = kin.position_i + kin.velocity_i * dt;
    kin.position_j = kin.position_j + kin.velocity_j * dt;
    if (!(thmc::norm(kin.position_j - kin.position_i) > Real(0))) return;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::run_input(data, size, [&] {
    fuzz::Input in(data, size);
    fuzz::with_model(in.choice(11), [&](auto model) { run<decltype(model)>(in); });
  });
}
