#include "size_effect.hpp"

#include <algorithm>

namespace dem {

thmc::HydrateProperties<double> scene_hydrate_properties(const Config& c, thmc::HydrateOptions<double> options,
                                                         double bond_volume) {
  const double alpha = c.size_effect == "weibull"
                           ? thmc::alpha_s(thmc::weibull_size_effect(c.weibull_modulus), bond_volume)
                           : c.alpha_s;
  options.size_effect = thmc::constant_size_effect(alpha * c.distance_factor);
  thmc::HydrateProperties<double> h = thmc::hydrate_properties(
      thmc::Environment<double>{c.temperature, c.pore_pressure, c.salinity}, options);
  if (c.distance_factor != 1.0) {
    h.stability_distance *= c.distance_factor;
    h.youngs_modulus = thmc::unchecked::secant_modulus(h.stability_distance);
  }
  return h;
}

}  // namespace dem
