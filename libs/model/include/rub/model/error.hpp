#pragma once
// Errors shared by every rub library.
//
// Three kinds of trouble, three mechanisms (STYLE.md 5):
//  - bugs: RUB_DEMAND (always checked) and RUB_ASSERT (debug builds) print the
//    condition, file and line and abort;
//  - bad input: InputError, whose message names the file, the line (where there
//    is one), the key and the violated constraint;
//  - numerical trouble in a hot loop: a returned Status (rub/elements/element.hpp).

#include <stdexcept>
#include <string>

namespace rub {

// Bad input: a file that cannot be read, a key out of range, a DOF not in the
// model. what() is the complete message a user sees, e.g.
//   "case.toml:12:1: [element 3] clearance = -1e-4: must be >= 0".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Formats "file:line: what" (line omitted when <= 0) as an InputError.
InputError input_error(const std::string& file, long line, const std::string& what);

[[noreturn]] void demand_failed(const char* condition, const char* file, int line,
                                const std::string& message);

}  // namespace rub

#define RUB_DEMAND(condition, ...)                                                  \
  do {                                                                              \
    if (!(condition)) ::rub::demand_failed(#condition, __FILE__, __LINE__, "" __VA_ARGS__); \
  } while (0)

#ifdef NDEBUG
#define RUB_ASSERT(condition, ...) ((void)0)
#else
#define RUB_ASSERT(condition, ...) RUB_DEMAND(condition, __VA_ARGS__)
#endif
