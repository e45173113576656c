#pragma once
// Builds elements from case-file tables. Neither solver knows an element class
// by name: cases calls these, solvers see only the Element contract.

#include <memory>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/elements/params.hpp"
#include "rub/model/linear_model.hpp"

namespace rub {

// One [[element]] table: params.string("type") selects the element. Every
// parameter is checked here; errors name the table's position and the key.
std::unique_ptr<Element> make_element(const Params& params, const LinearModel& model);

// The [damping] table: rayleigh = { alpha, beta } and/or modal = ratio | [ratios].
std::vector<std::unique_ptr<Element>> make_damping(const Params& damping, const LinearModel& model);

// The element types make_element knows, for messages and --help.
std::vector<std::string> element_types();

}  // namespace rub
