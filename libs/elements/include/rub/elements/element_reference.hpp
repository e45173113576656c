#pragma once
// The element reference: the documentation of every registered element type
// and of [damping], generated from their declarations (element_declaration.hpp).
// It owns the format of the key tables in data/examples/README.md (the block
// between kReferenceBegin and kReferenceEnd, checked by test_element_docs) and
// of `rubtm --list-elements` / `rubhb --list-elements`.

#include <string>
#include <string_view>

#include "rub/elements/element_declaration.hpp"

namespace rub {

// The markers around the generated block in data/examples/README.md.
inline constexpr std::string_view kReferenceBegin =
    "<!-- BEGIN element reference: generated from the element declarations by "
    "`rubtm --list-elements --markdown`; `cmake --build build --target element_docs` "
    "rewrites it, test_element_docs checks it. Do not edit by hand. -->";
inline constexpr std::string_view kReferenceEnd = "<!-- END element reference -->";

// Markdown of one table declaration: a heading (level `depth`: 3 gives "###"),
// the summary, the key table, the rules, then the tables of its nested keys.
std::string table_markdown(const TableDeclaration& table, int depth = 3);
// The whole block between the markers (markers excluded): [damping], then every
// element type in name order.
std::string element_reference_markdown();

// Plain text for a terminal: one type (an element type, or "damping"), or every
// one when `type` is empty. Throws InputError for an unknown type, naming the known ones.
std::string element_reference_text(std::string_view type = {});

// `document` with the text between the markers replaced by `block`. Throws
// InputError when the markers are missing or out of order.
std::string replace_reference_block(const std::string& document, const std::string& block);
// The text between the markers of `document` (throws as above).
std::string reference_block_of(const std::string& document);

}  // namespace rub
