#pragma once
// Minimal JSON text helpers for summary.json (no dependency for a flat object).

#include <string>

namespace rub::detail {

// A JSON string literal with quotes, backslashes and control characters escaped.
std::string json_string(const std::string& s);
// Shortest round-trip form of a finite number; "null" for NaN and infinities.
std::string json_number(double x);

}  // namespace rub::detail
