#pragma once
// A small TOML emitter for the resolved case (private to libs/cases): numbers in
// their shortest round-trip form, tables that were inline stay inline, plain
// keys before sub-tables, arrays of tables as [[name]].
#include <toml++/toml.h>

#include <string>

namespace rub::detail {

std::string write_toml(const toml::table& root);
// One value as TOML text (used for messages and the emitter).
std::string toml_value_text(const toml::node& node);

}  // namespace rub::detail
