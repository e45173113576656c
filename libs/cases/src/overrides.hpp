#pragma once
// --set key=value overrides (private to libs/cases); the syntax is documented in
// overrides.cpp and data/examples/README.md.
#include <toml++/toml.h>

#include <string>

#include "toml_params.hpp"

namespace rub::detail {

// Applies one "key=value" to the parsed case; records the canonical dotted path
// in ctx.overrides so that messages about the key name the --set. Throws
// InputError ("case.toml: --set ...: what") on a malformed override.
void apply_override(toml::table& root, const std::string& text, CaseContext& ctx);

// --unset key: removes a key (speed.duration) or a whole array entry
// (element.3) from the parsed case. Throws InputError when the key is not there.
void apply_removal(toml::table& root, const std::string& path, CaseContext& ctx);

}  // namespace rub::detail
