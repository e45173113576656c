#pragma once
// Scratch folders and whole-file reads for the tests. A scratch folder is named
// by the test program and its pid, so two tests (or a test and its _long
// variant) running at once under ctest -j never share one.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rub::test {

// temp/<prefix><pid>, created (not emptied): this test process's folder.
inline std::filesystem::path process_dir(const std::string& prefix) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / (prefix + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  return d;
}

// temp/<prefix><pid>/<name>, emptied and created.
inline std::filesystem::path scratch_dir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path d = process_dir(prefix) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// The whole file, byte for byte ("" when it cannot be opened).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace rub::test
