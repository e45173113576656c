#include "rub/model/input_file.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "rub/model/error.hpp"

namespace rub {
namespace {

std::string size_text(std::uintmax_t bytes) {
  char buf[64];
  const double mib = static_cast<double>(bytes) / (1024.0 * 1024.0);
  if (mib >= 1024.0)
    std::snprintf(buf, sizeof(buf), "%.1f GiB", mib / 1024.0);
  else if (mib >= 1.0)
    std::snprintf(buf, sizeof(buf), "%.1f MiB", mib);
  else
    std::snprintf(buf, sizeof(buf), "%ju bytes", bytes);
  return buf;
}

}  // namespace

std::uintmax_t input_limit(std::uintmax_t limit) {
  if (const char* env = std::getenv("RUB_MAX_INPUT_MB"); env && *env) {
    char* end = nullptr;
    const double mb = std::strtod(env, &end);
    if (end && *end == '\0' && std::isfinite(mb) && mb > 0.0 && mb < 1e12)
      return static_cast<std::uintmax_t>(mb * 1024.0 * 1024.0);
  }
  return limit;
}

std::uintmax_t check_input_file(const std::filesystem::path& path, std::uintmax_t limit,
                                std::string_view what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  const std::string name = path.string() + ": ";
  if (ec || !fs::exists(st))
    throw InputError(name + "cannot open file (No such file or directory)");
  if (fs::is_directory(st))
    throw InputError(name + "is a directory, expected a " + std::string(what));
  if (!fs::is_regular_file(st))
    throw InputError(name + "is not a regular file (a pipe or a device?): a " + std::string(what) +
                     " must be a file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec)
    throw InputError(name + "cannot read the " + std::string(what) + " (" + ec.message() + ")");
  const std::uintmax_t most = input_limit(limit);
  if (size > most)
    throw InputError(name + "the " + std::string(what) + " is " + size_text(size) +
                     ", more than rub reads from one (" + size_text(most) +
                     "); if it really is that large, set RUB_MAX_INPUT_MB");
  return size;
}

}  // namespace rub
