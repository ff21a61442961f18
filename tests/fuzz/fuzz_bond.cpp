// libFuzzer target: the checked bond functions (geometry, creation, saturation and the
// S_MH -> lambda solver, stiffness, failure envelope, properties) in double and float. Each
// call either throws thmc::invalid_argument or returns finite values.
#include <thmc/bond.hpp>
#include <vector>

#include "fuzz_common.hpp"

namespace {

using fuzz::call_checked;
using fuzz::to_real;

template <class Real>
void check(const char* f, const thmc::BondGeometry<Real>& g) {
  FUZZ_FINITE(f, g.bond_radius);
  FUZZ_FINITE(f, g.bond_width);
  FUZZ_FINITE(f, g.cap_height_1);
  FUZZ_FINITE(f, g.cap_height_2);
  FUZZ_FINITE(f, g.lens_cap_height_1);
  FUZZ_FINITE(f, g.lens_cap_height_2);
  FUZZ_FINITE(f, g.centre_distance);
  FUZZ_FINITE(f, g.rim_height);
  FUZZ_FINITE(f, g.equivalent_diameter);
  FUZZ_FINITE(f, g.slenderness);
  FUZZ_FINITE(f, g.diameter_ratio);
}

template <class Real>
void check(const char* f, const thmc::BondStiffness<Real>& k) {
  FUZZ_FINITE(f, k.normal);
  FUZZ_FINITE(f, k.shear);
  FUZZ_FINITE(f, k.rolling);
  FUZZ_FINITE(f, k.twisting);
}

template <class Real>
void check(const char* f, const thmc::EnvelopeResult<Real>& e) {
  // utilisation is +inf by definition when the envelope has collapsed (zero resistances)
  if (std::isnan(e.utilisation)) fuzz::fail(f, "utilisation is NaN");
  if (e.broken != (e.utilisation >= Real(1))) fuzz::fail(f, "broken disagrees with utilisation", e.utilisation);
}

template <class Real>
void check(const char* f, const thmc::BondProperties<Real>& p) {
  FUZZ_FINITE(f, p.normal_stiffness);
  FUZZ_FINITE(f, p.rolling_stiffness);
  FUZZ_FINITE(f, p.tensile_resistance);
  FUZZ_FINITE(f, p.compressive_resistance);
  FUZZ_FINITE(f, p.bond_radius);
}

template <class Real>
void geometry(fuzz::Input& in) {
  const Real r1 = to_real<Real>(in.real(1e-5, 1e-3)), r2 = to_real<Real>(in.real(1e-5, 1e-3));
  const Real gap = to_real<Real>(in.real(-2e-4, 2e-4)), lambda = to_real<Real>(in.real(0.0, 1.0));
  const Real rb = to_real<Real>(in.real(0.0, 1e-3)), m_cri = to_real<Real>(in.real(0.0, 0.5));
  const Real bw = to_real<Real>(in.real(1e-6, 2e-3)), D = to_real<Real>(in.real(1e-5, 2e-3));
  call_checked("bond_radius", [&] { FUZZ_FINITE("bond_radius", thmc::bond_radius(r1, r2, lambda)); });
  call_checked("bond_width", [&] { FUZZ_FINITE("bond_width", thmc::bond_width(r1, r2, lambda)); });
  call_checked("cap_height", [&] { FUZZ_FINITE("cap_height", thmc::cap_height(r1, rb)); });
  call_checked("lens_cap_height", [&] { FUZZ_FINITE("lens_cap_height", thmc::lens_cap_height(r1, r2, gap)); });
  call_checked("equivalent_diameter", [&] { FUZZ_FINITE("equivalent_diameter", thmc::equivalent_diameter(r1, r2)); });
  call_checked("slenderness", [&] { FUZZ_FINITE("slenderness", thmc::slenderness(gap, bw)); });
  call_checked("diameter_ratio", [&] { FUZZ_FINITE("diameter_ratio", thmc::diameter_ratio(D, bw)); });
  call_checked("bond_geometry", [&] { check("bond_geometry", thmc::bond_geometry(r1, r2, gap, lambda)); });
  call_checked("hydrate_volume", [&] { FUZZ_FINITE("hydrate_volume", thmc::hydrate_volume(r1, r2, gap, lambda)); });
  call_checked("forms_bond", [&] { (void)thmc::forms_bond(r1, r2, gap, lambda, m_cri); });
}

template <class Real>
void saturation(fuzz::Input& in) {
  const unsigned n = in.choice(13);
  std::vector<thmc::ParticlePair<Real>> pairs(n);
  for (auto& p : pairs) {
    p.r1 = to_real<Real>(in.real(1e-5, 1e-3));
    p.r2 = to_real<Real>(in.real(1e-5, 1e-3));
    p.gap = to_real<Real>(in.real(-1e-4, 1e-4));
  }
  const Real void_volume = to_real<Real>(in.real(1e-13, 1e-8));
  const Real lambda = to_real<Real>(in.real(0.0, 1.0)), m_cri = to_real<Real>(in.real(0.0, 0.5));
  const Real target = to_real<Real>(in.real(0.0, 1.0)), tolerance = to_real<Real>(in.real(1e-10, 1e-2));
  const int max_iterations = int(in.byte()) - 8;
  call_checked("hydrate_saturation", [&] {
    const auto s = thmc::hydrate_saturation(pairs, void_volume, lambda, m_cri);
    FUZZ_FINITE("hydrate_saturation", s.saturation);
    FUZZ_FINITE("hydrate_saturation", s.hydrate_volume);
  });
  call_checked("solve_radius_multiplier", [&] {
    const auto r = thmc::solve_radius_multiplier(pairs, void_volume, target, m_cri, tolerance, max_iterations);
    FUZZ_FINITE("solve_radius_multiplier", r.lambda);
    FUZZ_FINITE("solve_radius_multiplier", r.achieved_saturation);
    FUZZ_FINITE("solve_radius_multiplier", r.lambda_below);
    FUZZ_FINITE("solve_radius_multiplier", r.saturation_below);
    FUZZ_FINITE("solve_radius_multiplier", r.lambda_above);
    FUZZ_FINITE("solve_radius_multiplier", r.saturation_above);
    if (!(r.lambda > Real(0) && r.lambda <= Real(1)))
      fuzz::fail("solve_radius_multiplier", "lambda outside (0, 1]", r.lambda);
    if (r.iterations < 0 || r.iterations > max_iterations + 2)
      fuzz::fail("solve_radius_multiplier", "iterations outside the budget", r.iterations);
  });
}

template <class Real>
void stiffness(fuzz::Input& in) {
  const Real n = to_real<Real>(in.real(1.0, 100.0)), m = to_real<Real>(in.real(1e-4, 10.0));
  const Real E = to_real<Real>(in.real(1e6, 1e10)), nu = to_real<Real>(in.real(-1.0, 0.5));
  const Real r1 = to_real<Real>(in.real(1e-5, 1e-3)), r2 = to_real<Real>(in.real(1e-5, 1e-3));
  const Real gap = to_real<Real>(in.real(-2e-4, 2e-4)), lambda = to_real<Real>(in.real(0.0, 1.0));
  const Real floor = to_real<Real>(in.real(1e-3, 1.0)), k = to_real<Real>(in.real(0.0, 1e8));
  call_checked("normal_stiffness_factor",
               [&] { FUZZ_FINITE("normal_stiffness_factor", thmc::normal_stiffness_factor(n, m)); });
  call_checked("rolling_stiffness_factor",
               [&] { FUZZ_FINITE("rolling_stiffness_factor", thmc::rolling_stiffness_factor(n, m)); });
  call_checked("normal_stiffness_factor_paper_form", [&] {
    FUZZ_FINITE("normal_stiffness_factor_paper_form", thmc::normal_stiffness_factor_paper_form(n, m));
  });
  call_checked("rolling_stiffness_factor_paper_form", [&] {
    FUZZ_FINITE("rolling_stiffness_factor_paper_form", thmc::rolling_stiffness_factor_paper_form(n, m));
  });
  call_checked("bond_shear_stiffness", [&] { FUZZ_FINITE("bond_shear_stiffness", thmc::bond_shear_stiffness(k, nu)); });
  call_checked("bond_twisting_stiffness",
               [&] { FUZZ_FINITE("bond_twisting_stiffness", thmc::bond_twisting_stiffness(k, nu)); });
  call_checked("bond_stiffness",
               [&] { check("bond_stiffness", thmc::bond_stiffness(E, nu, r1, r2, gap, lambda, floor)); });
  static const auto rule1 = thmc::make_gauss_legendre_rule<Real, 1>();
  static const auto rule8 = thmc::make_gauss_legendre_rule<Real, 8>();
  call_checked("bond_stiffness_gauss_legendre<1>", [&] {
    check("bond_stiffness_gauss_legendre<1>",
          thmc::bond_stiffness_gauss_legendre(rule1, E, nu, r1, r2, gap, lambda, floor));
  });
  call_checked("bond_stiffness_gauss_legendre<8>", [&] {
    check("bond_stiffness_gauss_legendre<8>",
          thmc::bond_stiffness_gauss_legendre(rule8, E, nu, r1, r2, gap, lambda, floor));
  });
}

template <class Real>
void envelope(fuzz::Input& in) {
  const Real st = to_real<Real>(in.real(0.0, 1e8)), sc = to_real<Real>(in.real(0.0, 1e9));
  const Real rb = to_real<Real>(in.real(0.0, 1e-3));
  const Real Fn = to_real<Real>(in.real(-1e3, 1e3)), Fs = to_real<Real>(in.real(0.0, 1e3));
  const Real Mr = to_real<Real>(in.real(0.0, 1.0)), Mt = to_real<Real>(in.real(0.0, 1.0));
  thmc::BondResistances<Real> r{};
  const bool made = call_checked("bond_resistances", [&] {
    r = thmc::bond_resistances(st, sc, rb);
    FUZZ_FINITE("bond_resistances", r.tensile);
    FUZZ_FINITE("bond_resistances", r.compressive);
    FUZZ_FINITE("bond_resistances", r.bond_radius);
  });
  if (!made || in.choice(4) == 0) {  // resistances given directly
    r.tensile = to_real<Real>(in.real(0.0, 1e3));
    r.compressive = to_real<Real>(in.real(0.0, 1e4));
    r.bond_radius = to_real<Real>(in.real(0.0, 1e-3));
  }
  call_checked("envelope_discriminant",
               [&] { FUZZ_FINITE("envelope_discriminant", thmc::envelope_discriminant(Fn, r)); });
  call_checked("shear_resistance", [&] { FUZZ_FINITE("shear_resistance", thmc::shear_resistance(Fn, r)); });
  call_checked("rolling_resistance", [&] { FUZZ_FINITE("rolling_resistance", thmc::rolling_resistance(Fn, r)); });
  call_checked("twisting_resistance", [&] { FUZZ_FINITE("twisting_resistance", thmc::twisting_resistance(Fn, r)); });
  call_checked("is_broken", [&] { (void)thmc::is_broken(Fn, Fs, Mr, Mt, r); });
  call_checked("is_broken_squared", [&] { (void)thmc::is_broken_squared(Fn, Fs * Fs, Mr * Mr, Mt * Mt, r); });
  call_checked("envelope_check", [&] { check("envelope_check", thmc::envelope_check(Fn, Fs, Mr, Mt, r)); });
  call_checked("envelope_check_squared", [&] {
    check("envelope_check_squared", thmc::envelope_check_squared(Fn, Fs * Fs, Mr * Mr, Mt * Mt, r));
  });
}

template <class Real>
void properties(fuzz::Input& in) {
  thmc::BondParameters<Real> bond{};
  bond.radius_multiplier = to_real<Real>(in.real(0.0, 1.0));
  bond.critical_slenderness = to_real<Real>(in.real(0.0, 0.5));
  bond.slenderness_floor = to_real<Real>(in.real(1e-3, 1.0));
  thmc::HydrateProperties<Real> h{};
  h.youngs_modulus = to_real<Real>(in.real(1e6, 1e10));
  h.compressive_strength = to_real<Real>(in.real(0.0, 1e9));
  h.tensile_strength = to_real<Real>(in.real(0.0, 1e8));
  h.stability_distance = to_real<Real>(in.real(0.0, 5.0));
  h.zone = static_cast<thmc::Zone>(in.choice(3));
  const Real r1 = to_real<Real>(in.real(1e-5, 1e-3)), r2 = to_real<Real>(in.real(1e-5, 1e-3));
  const Real gap = to_real<Real>(in.real(-2e-4, 2e-4));
  call_checked("validate(BondParameters)", [&] { thmc::validate(bond); });
  call_checked("bond_properties", [&] { check("bond_properties", thmc::bond_properties(r1, r2, gap, bond, h)); });
}

template <class Real>
void run(fuzz::Input& in) {
  switch (in.choice(5)) {
    case 0:
      geometry<Real>(in);
      break;
    case 1:
      saturation<Real>(in);
      break;
    case 2:
      stiffness<Real>(in);
      break;
    case 3:
      envelope<Real>(in);
      break;
    default:
      properties<Real>(in);
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::run_input(data, size, [&] {
    fuzz::Input in(data, size);
    if (in.choice(2) == 0)
      run<double>(in);
    else
      run<float>(in);
  });
}
