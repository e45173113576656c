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
#include <vector>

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

inline std::filesystem::path write_input(std::string_view name, std::string_view text) {
  return write_input(name, reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

// The input split at lines `%%` into `n` parts (the last takes the rest;
// missing parts are empty), for harnesses whose parser reads several files.
inline std::vector<std::string_view> split_parts(std::string_view text, size_t n) {
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < n) {
    size_t at = std::string_view::npos;
    if (text.substr(0, 3) == "%%\n") at = 0;
    else if (const size_t k = text.find("\n%%\n"); k != std::string_view::npos) at = k + 1;
    if (at == std::string_view::npos) break;
    parts.push_back(text.substr(0, at));
    text.remove_prefix(at + 3);
  }
  parts.push_back(text);
  parts.resize(n);
  return parts;
}

inline std::string_view as_text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace rub::fuzz
