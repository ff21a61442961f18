// Bond properties of the THMC model at the paper's test conditions: T = 278 K, pore pressure
// 10 MPa, salinity 0/3/6/10 wt% NaCl, both readings of the stability distance L; then the
// constants of a lambda = 0.9 bond between two 0.1 mm grains at contact.
//
//   thmc_bond_table            prints the tables
#include <thmc/bond.hpp>

#include <cstdio>

int main() {
  using thmc::Normalisation;
  const double T = 278.0, P = 10e6, r = 1e-4;
  const thmc::BondParameters<double> bond{};  // lambda = 0.9, m_cri = 0.05, m_floor = 0.05
  std::printf("THMC bond model at T = %.0f K, P = %.0f MPa (alpha_s = 30)\n\n", T, P / 1e6);
  for (const Normalisation norm : {Normalisation::published, Normalisation::geometric}) {
    std::printf("L normalisation: %s\n", norm == Normalisation::published ? "published (eq. 22 as printed)"
                                                                          : "geometric (true distance)");
    std::printf("%6s %9s %9s %5s %9s %9s %10s %9s\n", "w wt%", "P_eq MPa", "L", "zone", "q_max MPa", "E50 MPa",
                "sigma_c MPa", "sigma_t MPa");
    for (const double w : {0.0, 3.0, 6.0, 10.0}) {
      thmc::HydrateOptions<double> options{};
      options.normalisation = norm;
      const auto h = thmc::hydrate_properties(thmc::Environment<double>{T, P, w}, options);
      std::printf("%6.0f %9.3f %9.5f %5s %9.3f %9.1f %10.1f %9.3f\n", w, thmc::equilibrium_pressure(T, w) / 1e6,
                  h.stability_distance, h.zone == thmc::Zone::I ? "I" : h.zone == thmc::Zone::II ? "II" : "III",
                  thmc::peak_deviator_stress(h.stability_distance) / 1e6, h.youngs_modulus / 1e6,
                  h.compressive_strength / 1e6, h.tensile_strength / 1e6);
    }
    std::printf("\n");
  }

  std::printf("Bond between two r = %.2g mm grains at contact (g = 0), lambda = %.2g, geometric L (the default):\n",
              r * 1e3, bond.radius_multiplier);
  std::printf("%6s %11s %10s %10s %12s %12s %9s %9s\n", "w wt%", "V_MH mm^3", "K_nb N/m", "K_sb N/m",
              "K_rb N m/rad", "K_tb N m/rad", "R_nt N", "R_nc N");
  for (const double w : {0.0, 3.0, 6.0, 10.0}) {
    const auto h = thmc::hydrate_properties(thmc::Environment<double>{T, P, w});
    const auto k = thmc::bond_stiffness(h.youngs_modulus, 0.32, r, r, 0.0, bond.radius_multiplier,
                                        bond.slenderness_floor);
    const auto b = thmc::bond_properties(r, r, 0.0, bond, h);
    std::printf("%6.0f %11.4e %10.4g %10.4g %12.4g %12.4g %9.4g %9.4g\n", w,
                thmc::hydrate_volume(r, r, 0.0, bond.radius_multiplier) * 1e9, k.normal, k.shear, k.rolling,
                k.twisting, b.tensile_resistance, b.compressive_resistance);
  }
  return 0;
}
