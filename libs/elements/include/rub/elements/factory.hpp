#pragma once
// The element registry: builds elements from case-file tables. Neither solver
// knows an element class by name: cases calls these, solvers see only the
// Element contract.
//
// Each element type is declared once, in its own .cpp, by an
// ElementDeclaration (element_declaration.hpp): its keys (kind, default, unit,
// constraint, meaning) and its builder. The registry (factory.cpp) lists the
// declarations, one line per type; make_element finds the type's declaration
// and hands the table, seen through it, to the builder. The key tables of
// data/examples/README.md and `rubtm --list-elements` are generated from the
// same declarations (element_reference.hpp). The [damping] table is declared
// the same way (damping.hpp: make_damping).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rub/elements/damping.hpp"
#include "rub/elements/element.hpp"
#include "rub/elements/element_declaration.hpp"
#include "rub/elements/params.hpp"
#include "rub/model/linear_model.hpp"

namespace rub {

// One [[element]] table: params.string("type") selects the element. Every
// parameter is checked by the type's declaration and builder; errors name the
// table's position and the key.
std::unique_ptr<Element> make_element(const Params& params, const LinearModel& model);

// The element types make_element knows (sorted), for messages and --help.
std::vector<std::string> element_types();

// Every registered element declaration, sorted by type.
const std::vector<const ElementDeclaration*>& element_declarations();
// The declaration of `type`, or null.
const ElementDeclaration* find_element_declaration(std::string_view type);

}  // namespace rub
