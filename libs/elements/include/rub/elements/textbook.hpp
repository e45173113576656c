#pragma once
// The textbook elements that validation holds against closed forms, for callers
// that use several: cubic spring, gap spring, dashpot, harmonic force. Each
// lives in the header and source named for it; this header only includes them.

#include "rub/elements/cubic_spring.hpp"
#include "rub/elements/dashpot.hpp"
#include "rub/elements/gap_spring.hpp"
#include "rub/elements/harmonic_force.hpp"
