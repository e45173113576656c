// The wear-map reader (libs/elements/src/liner_case.cpp, read_wear_file): a
// rubtm wear.csv read back as a liner's initial wear. The first byte chooses
// the liner the file is read for (cells 1..16, one track or LE/TE, element 1
// or 2, the last snapshot or t = 0.5); the rest is the file.
#include <algorithm>
#include <string>
#include <vector>

#include "harness.hpp"
#include "rub/elements/liner_case.hpp"
#include "rub/model/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const uint8_t b = data[0];
  rub::WearFileSpec spec;
  spec.file = rub::fuzz::write_input("wear.csv", data + 1, size - 1);
  spec.key = "[element 1].liner.wear_file";
  spec.cells = 1 + (b & 15);
  if (b & 16) spec.time = 0.5;
  spec.tracks = (b & 32) ? std::vector<std::string>{"track"} : std::vector<std::string>{"LE", "TE"};
  spec.element = 1 + ((b >> 6) & 1);
  spec.depth = 1e-3;
  try {
    const auto wear = rub::read_wear_file(spec);
    // The reader promises every cell of every track, each in [0, depth].
    if (wear.size() != spec.tracks.size()) __builtin_trap();
    for (const auto& track : wear) {
      if (track.size() != std::size_t(spec.cells)) __builtin_trap();
      for (double w : track)
        if (!(w >= 0.0 && w <= spec.depth)) __builtin_trap();
    }
  } catch (const rub::InputError&) {
  }
  return 0;
}
