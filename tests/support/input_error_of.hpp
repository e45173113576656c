#pragma once
// what() of the InputError a callable throws, for tests of bad input.

#include <string>

#include "rub/model/error.hpp"

namespace rub::testing {

// what() of the InputError that f throws, or "<no error>".
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace rub::testing
