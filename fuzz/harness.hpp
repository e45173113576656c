#pragma once
// Shared by the fuzz harnesses (fuzz/): every harness defines
//   extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
// which feeds the bytes to one parser and accepts exactly one outcome for bad
// input: rub::InputError. Anything else -- a crash, a sanitizer report, another
// exception, a hang, a large allocation -- is a finding.
//
// Built with clang and -DRUB_FUZZ=ON the harnesses link libFuzzer; in every
// other build replay_main.cpp replays the committed corpus (CTest label `fuzz`).
// The readers take paths, so the input goes to a file in a folder of this process.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace rub::fuzz {

// This process's scratch folder (removed at exit by the replay; libFuzzer's
// workers each have their own).
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("rub_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// Writes the bytes to scratch_dir()/name and returns the path.
inline std::filesystem::path write_input(std::string_view name, const uint8_t* data, size_t size) {
  const std::filesystem::path p = scratch_dir() / std::string(name);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

inline std::string_view as_text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace rub::fuzz
