// thmc: the host's door, everything a bonded contact needs.
#pragma once

#include "thmc/config.hpp"
#include "thmc/error.hpp"
