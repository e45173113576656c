#pragma once
// libs/harmonic: multi-harmonic balance with AFT, condensation onto the
// non-linear DOFs, a Ceres corrector, continuation over speed and stability.
// Umbrella header; see the unit headers for each part.

#include "rub/harmonic/aft.hpp"
#include "rub/harmonic/condensation.hpp"
#include "rub/harmonic/continuation.hpp"
#include "rub/harmonic/corrector.hpp"
#include "rub/harmonic/options.hpp"
#include "rub/harmonic/solution.hpp"
#include "rub/harmonic/stability.hpp"
#include "rub/harmonic/system.hpp"
#include "rub/harmonic/version.hpp"
