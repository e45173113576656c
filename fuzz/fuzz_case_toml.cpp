// The TOML case loader through all its checks (libs/cases: toml++, the key
// checks of every table, the model from inline matrices or from files, the
// elements, the schedule, the channels, --set and --unset). An input is a case
// file, optionally followed by a line "%%" and one override per line:
// "key=value" is a --set, "-key" an --unset. Relative paths in the case resolve
// in a folder holding a small valid model (m.mtx, k.mtx, dofs.csv) and a table
// (speed.csv), so the fuzzer reaches the file-based paths (each reader has its
// own harness too).
// Each input is loaded for rubtm and for rubhb.
#include <fstream>
#include <string>
#include <vector>

#include "harness.hpp"
#include "rub/cases/case.hpp"
#include "rub/model/error.hpp"

namespace {

void put(const std::filesystem::path& p, const char* text) { std::ofstream(p) << text; }

const std::filesystem::path& case_dir() {
  static const std::filesystem::path dir = [] {
    const auto d = rub::fuzz::scratch_dir() / "case";
    std::filesystem::create_directories(d);
    put(d / "m.mtx",
        "%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 10.0\n2 2 10.0\n");
    put(d / "k.mtx",
        "%%MatrixMarket matrix coordinate real symmetric\n2 2 3\n1 1 1.0e6\n2 1 -1.0e3\n2 2 "
        "1.0e6\n");
    put(d / "dofs.csv", "index,node,component,partition\n1,disk,x,rotor\n2,disk,y,rotor\n");
    put(d / "speed.csv", "t,omega\n0.0,100.0\n1.0,200.0\n");
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view all = rub::fuzz::as_text(data, size);
  std::string_view text = all;
  rub::LoadOptions options;
  if (const auto split = all.find("\n%%\n"); split != std::string_view::npos) {
    text = all.substr(0, split + 1);
    std::string_view rest = all.substr(split + 4);
    while (!rest.empty()) {
      const auto end = rest.find('\n');
      const std::string_view line = rest.substr(0, end);
      if (!line.empty() && line[0] == '-')
        options.removals.emplace_back(line.substr(1));
      else if (!line.empty())
        options.overrides.emplace_back(line);
      if (end == std::string_view::npos) break;
      rest.remove_prefix(end + 1);
    }
  }
  options.output_dir = rub::fuzz::scratch_dir() / "out";
  const std::filesystem::path file = case_dir() / "case.toml";
  for (const auto purpose : {rub::CasePurpose::transient, rub::CasePurpose::harmonic}) {
    options.purpose = purpose;
    try {
      const rub::Case c = rub::load_case_text(std::string(text), file, options);
      // The resolved case loads back to the same resolution (the documented contract).
      rub::LoadOptions again;
      again.purpose = purpose;
      const rub::Case d = rub::load_case_text(c.resolved, file, again);
      if (d.resolved != c.resolved) __builtin_trap();
    } catch (const rub::InputError&) {
    }
  }
  return 0;
}
