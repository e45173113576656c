#pragma once
// Private helpers shared by the element implementations: parameter checks that
// throw InputError naming the element and the key, and small output helpers.

#include <cmath>
#include <sstream>
#include <string>

#include "rub/elements/element.hpp"
#include "rub/model/error.hpp"

namespace rub::detail {

// "[element 3]" -> "element 3"; "" -> "".
inline std::string strip_brackets(const std::string& where) {
  if (where.size() >= 2 && where.front() == '[' && where.back() == ']')
    return where.substr(1, where.size() - 2);
  return where;
}

// "element 3 (annular_snub)" or just "annular_snub".
inline std::string describe_element(const std::string& where, const std::string& type) {
  const std::string w = strip_brackets(where);
  return w.empty() ? type : w + " (" + type + ")";
}

inline std::string format_number(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

// Throws "<type>: key = value: what" (or "[element 3] key = value: what").
[[noreturn]] inline void bad_param(const std::string& where, const std::string& type,
                                   const std::string& key, double value, const std::string& what) {
  const std::string prefix = where.empty() ? type : where;
  throw InputError(prefix + " " + key + " = " + format_number(value) + ": " + what);
}

inline void require_finite(const std::string& where, const std::string& type,
                           const std::string& key, double value) {
  if (!std::isfinite(value)) bad_param(where, type, key, value, "must be finite");
}
inline void require_positive(const std::string& where, const std::string& type,
                             const std::string& key, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) bad_param(where, type, key, value, "must be > 0");
}
inline void require_non_negative(const std::string& where, const std::string& type,
                                 const std::string& key, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) bad_param(where, type, key, value, "must be >= 0");
}

// Zeroes the Jacobians that were asked for.
inline void zero_jacobians(Mat* dfdq, Mat* dfdv) {
  if (dfdq) dfdq->setZero();
  if (dfdv) dfdv->setZero();
}

// Status::retry when a computed force is not finite.
inline Status finite_or_retry(const Vec& force) {
  return force.allFinite() ? Status::ok : Status::retry;
}

}  // namespace rub::detail
