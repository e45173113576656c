#pragma once
// Running the rubcms executable from a test: exit status, stdout, stderr, and a
// scratch folder per test process.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "scratch.hpp"
#include "spawn.hpp"

namespace rub::test {

// This test process's scratch folder (temp/rub_test_rubcms_<pid>/run), emptied once.
inline std::filesystem::path scratch() {
  static const std::filesystem::path d = scratch_dir("rub_test_rubcms_", "run");
  return d;
}

inline Run run(const std::string& exe, const std::vector<std::string>& args) {
  return run_captured(exe, args, scratch());
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The numbers of a flat JSON array member "key": [a, b, ...] in `json`.
inline std::vector<double> json_numbers(const std::string& json, const std::string& key) {
  std::vector<double> out;
  const size_t at = json.find("\"" + key + "\": [");
  if (at == std::string::npos) return out;
  size_t p = json.find('[', at) + 1;
  const size_t end = json.find(']', p);
  while (p < end) {
    size_t q = json.find_first_of(",]", p);
    out.push_back(std::stod(json.substr(p, q - p)));
    p = q + 1;
  }
  return out;
}

// A number member "key": x of `json` (the first one), NaN when absent or null.
inline double json_number(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::nan("");
  const std::string rest = json.substr(at + key.size() + 4);
  if (rest.rfind("null", 0) == 0) return std::nan("");
  return std::stod(rest);
}

}  // namespace rub::test
