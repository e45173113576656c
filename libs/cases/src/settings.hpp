#pragma once
// Bindings of the settings tables to their structs (private to libs/cases).
#include "rub/cases/case.hpp"
#include "toml_params.hpp"

namespace rub::detail {

// [timedomain] -> MarcherOptions and the duration (required for a transient run).
void bind_timedomain(const TomlParams& p, CasePurpose purpose, MarcherOptions* o,
                     double* duration);
// [harmonic] -> HarmonicSettings (speeds converted to rad/s).
void bind_harmonic(const TomlParams& p, HarmonicSettings* h);

}  // namespace rub::detail
