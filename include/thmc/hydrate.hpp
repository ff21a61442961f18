// thmc: the hydrate thermodynamics layer: phase equilibrium, stability distance L, strength and modulus,
// Weibull size effect, and bond properties from the environment (eqs. 15-24).
#pragma once

#include "thmc/config.hpp"
#include "thmc/hydrate/caveats.hpp"
#include "thmc/hydrate/domain.hpp"
#include "thmc/hydrate/equilibrium.hpp"
#include "thmc/hydrate/properties.hpp"
#include "thmc/hydrate/stability.hpp"
#include "thmc/hydrate/strength.hpp"
#include "thmc/hydrate/weibull.hpp"
