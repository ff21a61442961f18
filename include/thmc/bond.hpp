// thmc: the host's door, everything a bonded contact needs: hydrate properties from the
// environment, bond geometry and creation, stiffness, envelope, and the contact law.
#pragma once

#include "thmc/config.hpp"
#include "thmc/error.hpp"
#include "thmc/hydrate.hpp"
#include "thmc/bond/geometry.hpp"
#include "thmc/bond/saturation.hpp"
#include "thmc/bond/envelope.hpp"
#include "thmc/law.hpp"
#include "thmc/host.hpp"
#include "thmc/contact/timestep.hpp"
