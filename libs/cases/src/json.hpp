#pragma once
// Minimal JSON text helpers for summary.json: writing strings and numbers, and
// reading one number back by its path (no JSON library for a few lookups).

#include <optional>
#include <string>
#include <string_view>

namespace rub::detail {

// A JSON string literal with quotes, backslashes and control characters escaped.
std::string json_string(const std::string& s);
// Shortest round-trip form of a finite number; "null" for NaN and infinities.
std::string json_number(double x);

// The number at a dotted path of a JSON text: "steps" is a member of the top-level
// object (never a member of the same name inside a nested object), "a.b" the
// member b of the object a, "a.2" the third element of the array a; a member
// name may hold dots itself ("contact_events_per_point.element.3.LE"). true and
// false read as 1 and 0. Empty when the path does not lead to a number or a
// boolean, or the text is not JSON.
std::optional<double> json_number_at(std::string_view text, std::string_view path);

}  // namespace rub::detail
