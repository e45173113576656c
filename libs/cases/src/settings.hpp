#pragma once
// Bindings of the settings tables to their structs (private to libs/cases).
#include "rub/cases/case.hpp"
#include "toml_params.hpp"

namespace rub::detail {

// [timedomain] -> MarcherOptions and the duration (required for a transient run).
void bind_timedomain(const TomlParams& p, CasePurpose purpose, MarcherOptions* o,
                     double* duration);
// [harmonic] -> HarmonicOptions (speeds converted to rad/s; without a range,
// from_omega = to_omega = omega0, the speed at t = 0).
void bind_harmonic(const TomlParams& p, double omega0, HarmonicOptions* h);

}  // namespace rub::detail
