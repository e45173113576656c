#pragma once
// The external loads p(t) (DESIGN.md element 3), for callers that use several:
// unbalance, table force, harmonic force. Each lives in the header and source
// named for it; this header only includes them.

#include "rub/elements/harmonic_force.hpp"
#include "rub/elements/table_force.hpp"
#include "rub/elements/unbalance.hpp"
