// The bad-input corpus (tests/corpus): runs the rubtm executable on every
// NN_name.toml there and asserts, for each: exit status 2 (not a signal, not a
// crash), and stderr naming the file (with the line where there is one) and
// containing the expected fragment.
//
// Each corpus file opens with comment lines:
//   # <what is wrong>
//   # expect: <fragment of the message>
//   # where: <file[:line]>, e.g. 07_unknown_key.toml:14 or truncated_K.mtx:5
//   # args: <extra arguments>         (optional; {dir} is the corpus folder)
//   # case: <case path to pass instead of this file>  (optional)
#include <doctest/doctest.h>

#include <algorithm>
#include <optional>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scratch.hpp"
#include "spawn.hpp"

namespace fs = std::filesystem;

namespace {

struct Entry {
  fs::path file;
  std::string expect, where;
  std::vector<std::string> args;
  std::string case_arg;
};

Entry parse(const fs::path& file) {
  Entry e;
  e.file = file;
  e.case_arg = file.string();
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
    auto value = [&](const std::string& key) -> std::optional<std::string> {
      const std::string tag = "# " + key + ": ";
      if (line.rfind(tag, 0) != 0) return std::nullopt;
      return line.substr(tag.size());
    };
    if (auto v = value("expect")) e.expect = *v;
    if (auto v = value("where")) e.where = *v;
    if (auto v = value("case")) e.case_arg = (file.parent_path() / *v).string();
    if (auto v = value("args")) {
      std::istringstream s(*v);
      std::string a;
      while (s >> a) {
        // {dir} stands for the corpus folder (paths in arguments are not relative to it).
        for (size_t at = a.find("{dir}"); at != std::string::npos; at = a.find("{dir}"))
          a.replace(at, 5, file.parent_path().string());
        e.args.push_back(a);
      }
    }
  }
  return e;
}

}  // namespace

TEST_CASE("every corpus file is rejected with exit 2 and a message naming the file and line") {
  const fs::path corpus = RUB_CORPUS_DIR;
  std::vector<fs::path> files;
  for (const auto& f : fs::directory_iterator(corpus))
    if (f.path().extension() == ".toml") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  CHECK(files.size() >= 40);
  const fs::path scratch = rub::test::process_dir("rub_test_corpus_");
  fs::create_directories(scratch);
  int checked = 0;
  for (const auto& file : files) {
    const Entry e = parse(file);
    CAPTURE(file.filename().string());
    REQUIRE_FALSE(e.expect.empty());
    REQUIRE_FALSE(e.where.empty());
    std::vector<std::string> args = {e.case_arg, "-o", (scratch / "out").string()};
    args.insert(args.end(), e.args.begin(), e.args.end());
    const rub::test::Run r = rub::test::run_captured(RUB_RUBTM, args, scratch);  // no signal
    CAPTURE(r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find(e.where) != std::string::npos);
    CHECK(r.err.find(e.expect) != std::string::npos);
    // One message, no stack of noise: a single line ending in a newline.
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    ++checked;
  }
  MESSAGE(checked << " corpus files checked");
  fs::remove_all(scratch);
}
