// thmc: everything. A host that needs only bonded contacts includes <thmc/bond.hpp>.
#pragma once

#include "thmc/config.hpp"
#include "thmc/error.hpp"
#include "thmc/math/roots.hpp"
#include "thmc/bond.hpp"
