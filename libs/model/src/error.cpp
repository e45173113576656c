#include "rub/model/error.hpp"

#include <cstdio>
#include <cstdlib>

namespace rub {

InputError input_error(const std::string& file, long line, const std::string& what) {
  std::string message;
  message.reserve(file.size() + what.size() + 24);
  message.append(file);
  if (line > 0) message.append(":").append(std::to_string(line));
  message.append(": ").append(what);
  return InputError(message);
}

void demand_failed(const char* condition, const char* file, int line,
                   const std::string& message) {
  std::fprintf(stderr, "rub: internal error: %s failed at %s:%d%s%s\n", condition, file, line,
               message.empty() ? "" : ": ", message.c_str());
  std::abort();
}

}  // namespace rub
