// thmc: everything. A host that needs only bonded contacts includes <thmc/bond.hpp>.
#pragma once

#include "thmc/config.hpp"
#include "thmc/enums.hpp"
#include "thmc/error.hpp"
#include "thmc/math/roots.hpp"
#include "thmc/math/vec3.hpp"
#include "thmc/hydrate.hpp"
#include "thmc/contact/kinematics.hpp"
#include "thmc/contact/particle.hpp"
#include "thmc/contact/hertz_mindlin.hpp"
#include "thmc/describe.hpp"
#include "thmc/keys.hpp"
#include "thmc/state_text.hpp"
#include "thmc/compact.hpp"
#include "thmc/contact/timestep.hpp"
#include "thmc/bond.hpp"
#include "thmc/compositions.hpp"
