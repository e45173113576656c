#pragma once
// [model] -> LinearModel (private to libs/cases); keys documented in model_section.cpp.
#include <memory>

#include "rub/model/linear_model.hpp"
#include "toml_params.hpp"

namespace rub::detail {

// Builds the model of a [model] table. Throws InputError naming the case file,
// line and key (and, for a bad matrix file, that file and its line).
std::unique_ptr<LinearModel> build_model(const TomlParams& model);

}  // namespace rub::detail
