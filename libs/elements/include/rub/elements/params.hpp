#pragma once
// Params: a read-only view of one table of a case file (an [[element]], the
// [speed] or [damping] table), so that elements check their own parameters
// without knowing the file format. libs/cases implements it over toml++.
//
// Every key an element asks for (with has() or a getter) is recorded as an
// allowed key; after the element is built, the case loader reports any key in
// the table that nobody asked for as unknown. Getters throw the InputError of
// error(): file, line, the table's position ("[element 3]") and the key.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rub/model/error.hpp"

namespace rub {

class Params {
 public:
  virtual ~Params() = default;

  virtual bool has(std::string_view key) const = 0;
  // Required values: throw when absent or of the wrong type (an integer is
  // accepted where a number is wanted).
  virtual double number(std::string_view key) const = 0;
  virtual long integer(std::string_view key) const = 0;
  virtual bool boolean(std::string_view key) const = 0;
  virtual std::string string(std::string_view key) const = 0;
  virtual std::vector<double> numbers(std::string_view key) const = 0;
  virtual std::vector<std::string> strings(std::string_view key) const = 0;
  // A nested inline table (profile = { kind = "ramp", ... }) or array of tables.
  virtual std::unique_ptr<Params> table(std::string_view key) const = 0;
  virtual std::vector<std::unique_ptr<Params>> tables(std::string_view key) const = 0;

  // Optional values. When the key is absent the fallback is reported through
  // used_default(), so that the case loader can write it into the resolved case.
  double number_or(std::string_view key, double fallback) const {
    if (has(key)) return number(key);
    used_default(key, fallback);
    return fallback;
  }
  long integer_or(std::string_view key, long fallback) const {
    if (has(key)) return integer(key);
    used_default(key, fallback);
    return fallback;
  }
  bool boolean_or(std::string_view key, bool fallback) const {
    if (has(key)) return boolean(key);
    used_default(key, fallback);
    return fallback;
  }
  std::string string_or(std::string_view key, std::string fallback) const {
    if (has(key)) return string(key);
    used_default(key, fallback);
    return fallback;
  }

  // A default taken for an absent key (called by the *_or getters). The case
  // loader records it; other implementations may ignore it.
  using Value = std::variant<double, long, bool, std::string>;
  virtual void used_default(std::string_view key, const Value& value) const {
    (void)key, (void)value;
  }

  // An InputError for `key`: "case.toml:12:1: [element 3] clearance = -0.0001: must be >= 0"
  // (what = "must be >= 0"; the key's value is quoted when it exists).
  virtual InputError error(std::string_view key, std::string_view what) const = 0;
  // A path written in the case file, resolved against the case file's folder.
  virtual std::filesystem::path path(std::string_view key) const = 0;
  // "[element 3]" or "[speed]": where this table sits, for messages.
  virtual std::string where() const = 0;
};

}  // namespace rub
