// thmc: the bonded contact law now lives in <thmc/law.hpp>; this header keeps old includes working.
#pragma once

#include "thmc/law.hpp"
