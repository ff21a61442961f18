// libFuzzer target: the checked hydrate functions (equilibrium, stability, strength, Weibull,
// properties) in double and float. Each call either throws thmc::invalid_argument or returns
// finite values.
#include <thmc/hydrate.hpp>

#include "fuzz_common.hpp"

namespace {

using fuzz::call_checked;
using fuzz::to_real;

template <class Real>
struct Draw {
  Real T, P, w, alpha, L, xi, v_ref, v, m, ratio;
  thmc::Normalisation normalisation;
  thmc::TensileSolver solver;
  thmc::SizeEffectKind kind;
};

template <class Real>
Draw<Real> draw(fuzz::Input& in) {
  Draw<Real> d{};
  d.T = to_real<Real>(in.real(150.0, 350.0));
  d.P = to_real<Real>(in.real(1e4, 2e8));
  d.w = to_real<Real>(in.real(0.0, 26.4));
  d.alpha = to_real<Real>(in.real(0.1, 100.0));
  d.L = to_real<Real>(in.real(0.0, 5.0));
  d.xi = to_real<Real>(in.real(-60.0, 60.0));
  d.v_ref = to_real<Real>(in.real(1e-6, 1e-3));
  d.v = to_real<Real>(in.real(1e-18, 1e-3));
  d.m = to_real<Real>(in.real(0.5, 50.0));
  d.ratio = to_real<Real>(in.real(0.1, 10.0));
  d.normalisation = static_cast<thmc::Normalisation>(in.choice(4));  // 3: invalid
  d.solver = static_cast<thmc::TensileSolver>(in.choice(5));         // 4: invalid
  d.kind = static_cast<thmc::SizeEffectKind>(in.choice(3));          // 2: invalid
  return d;
}

template <class Real>
void check_stability(const char* f, const thmc::Stability<Real>& s) {
  FUZZ_FINITE(f, s.distance);
  if (!(s.distance >= Real(0))) fuzz::fail(f, "negative stability distance", s.distance);
  if (s.zone != thmc::Zone::I && s.zone != thmc::Zone::II && s.zone != thmc::Zone::III) fuzz::fail(f, "zone code");
}

template <class Real>
void run(fuzz::Input& in) {
  const Draw<Real> d = draw<Real>(in);
  using thmc::MoridisCurve;
  using thmc::PaperCurve;

  call_checked("salinity_factor", [&] { FUZZ_FINITE("salinity_factor", thmc::salinity_factor(d.w)); });
  call_checked("kink_temperature", [&] { FUZZ_FINITE("kink_temperature", thmc::kink_temperature(d.w)); });
  call_checked("equilibrium_pressure<Paper>",
               [&] { FUZZ_FINITE("equilibrium_pressure<Paper>", thmc::equilibrium_pressure<PaperCurve>(d.T, d.w)); });
  call_checked("equilibrium_pressure<Moridis>", [&] {
    FUZZ_FINITE("equilibrium_pressure<Moridis>", thmc::equilibrium_pressure<MoridisCurve>(d.T, Real(0)));
  });
  call_checked("equilibrium_pressure<Moridis>(w)", [&] {
    FUZZ_FINITE("equilibrium_pressure<Moridis>(w)", thmc::equilibrium_pressure<MoridisCurve>(d.T, d.w));
  });
  call_checked("equilibrium_temperature<Paper>", [&] {
    FUZZ_FINITE("equilibrium_temperature<Paper>", thmc::equilibrium_temperature<PaperCurve>(d.P, d.w));
  });
  call_checked("equilibrium_temperature<Moridis>", [&] {
    FUZZ_FINITE("equilibrium_temperature<Moridis>", thmc::equilibrium_temperature<MoridisCurve>(d.P, Real(0)));
  });
  call_checked("stability_zone", [&] {
    const thmc::Zone z = thmc::stability_zone(d.T, d.P, d.w);
    if (z != thmc::Zone::I && z != thmc::Zone::II && z != thmc::Zone::III) fuzz::fail("stability_zone", "zone code");
  });
  call_checked("stability", [&] { check_stability("stability", thmc::stability(d.T, d.P, d.w, d.normalisation)); });
  call_checked("stability_distance",
               [&] { FUZZ_FINITE("stability_distance", thmc::stability_distance(d.T, d.P, d.w, d.normalisation)); });

  call_checked("wright_omega", [&] { FUZZ_FINITE("wright_omega", thmc::wright_omega(d.xi)); });
  call_checked("peak_deviator_stress", [&] { FUZZ_FINITE("peak_deviator_stress", thmc::peak_deviator_stress(d.L)); });
  call_checked("secant_modulus", [&] { FUZZ_FINITE("secant_modulus", thmc::secant_modulus(d.L)); });
  call_checked("compressive_strength", [&] {
    FUZZ_FINITE("compressive_strength", thmc::compressive_strength(d.T, d.P, d.w, d.alpha, d.normalisation));
  });
  call_checked("tensile_strength", [&] {
    FUZZ_FINITE("tensile_strength", thmc::tensile_strength(d.T, d.P, d.w, d.alpha, d.normalisation));
  });
  call_checked("solve_tensile_strength", [&] {
    const auto s = thmc::solve_tensile_strength(d.T, d.P, d.w, d.alpha, d.normalisation, d.solver);
    FUZZ_FINITE("solve_tensile_strength", s.tensile_strength);
    FUZZ_FINITE("solve_tensile_strength", s.failure_stress);
  });

  call_checked("reference_cylinder_volume",
               [&] { FUZZ_FINITE("reference_cylinder_volume", thmc::reference_cylinder_volume<Real>()); });
  call_checked("weibull_strength_ratio",
               [&] { FUZZ_FINITE("weibull_strength_ratio", thmc::weibull_strength_ratio(d.v_ref, d.v, d.m)); });
  call_checked("weibull_modulus_from_ratio", [&] {
    FUZZ_FINITE("weibull_modulus_from_ratio", thmc::weibull_modulus_from_ratio(d.ratio, d.v_ref, d.v));
  });
  thmc::SizeEffect<Real> effect{};
  effect.kind = d.kind;
  effect.alpha = d.alpha;
  effect.weibull_modulus = d.m;
  effect.reference_volume = d.v_ref;
  call_checked("constant_size_effect", [&] { (void)thmc::constant_size_effect(d.alpha); });
  call_checked("weibull_size_effect", [&] { (void)thmc::weibull_size_effect(d.m, d.v_ref); });
  call_checked("alpha_s", [&] { FUZZ_FINITE("alpha_s", thmc::alpha_s(effect, d.v)); });

  call_checked("hydrate_properties", [&] {
    thmc::HydrateOptions<Real> options{};
    options.normalisation = d.normalisation;
    options.tensile_solver = d.solver;
    options.size_effect = effect;
    const auto h = thmc::hydrate_properties(thmc::Environment<Real>{d.T, d.P, d.w}, options, d.v);
    FUZZ_FINITE("hydrate_properties", h.youngs_modulus);
    FUZZ_FINITE("hydrate_properties", h.compressive_strength);
    FUZZ_FINITE("hydrate_properties", h.tensile_strength);
    FUZZ_FINITE("hydrate_properties", h.stability_distance);
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::run_input(data, size, [&] {
    fuzz::Input in(data, size);
    const unsigned real_type = in.choice(2);
    if (real_type == 0)
      run<double>(in);
    else
      run<float>(in);
  });
}
