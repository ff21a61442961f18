// Reference DEM: the bond properties a scene asks for, beyond the library's defaults: the size-effect
// factor alpha_s (hydrate.alpha_s), alpha_s per bond from its own volume (hydrate.size_effect = weibull,
// eq. 24 with the library's SizeEffect and thmc::size_effect_volume) and a factor on the stability distance L (hydrate.distance_factor).
#pragma once

#include <thmc/bond.hpp>

#include "config.hpp"

namespace dem {

/// E_b, sigma_c, sigma_t and L of one bond of volume bond_volume (m^3; used by size_effect = weibull only)
/// for the scene's environment, with `options.normalisation` as the reading of L. The size effect is
/// hydrate.alpha_s, or (v_ref/v)^(1/hydrate.weibull_modulus); hydrate.distance_factor f multiplies L:
/// sigma_c = alpha_s q_max(f L) and sigma_t solves P - s = alpha_s 69.38 MPa f L(T, s, w), i.e. the
/// library's values with alpha_s f in place of alpha_s, and E_b = E50(f L).
thmc::HydrateProperties<double> scene_hydrate_properties(const Config& c, thmc::HydrateOptions<double> options,
                                                         double bond_volume);

}  // namespace dem
