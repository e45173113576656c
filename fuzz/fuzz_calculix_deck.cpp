// CalculiX input-deck reader (libs/model/src/calculix.cpp, read_calculix_deck):
// *NODE, *NSET (GENERATE, sets of sets), sections, *INCLUDE. The input is the
// deck and one file it may include (`*INCLUDE, INPUT=part.inp`), split at a
// line `%%`.
#include <algorithm>
#include <string>
#include <vector>

#include "harness.hpp"
#include "rub/model/calculix.hpp"
#include "rub/model/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = rub::fuzz::split_parts(rub::fuzz::as_text(data, size), 2);
  const auto deck = rub::fuzz::write_input("deck.inp", parts[0]);
  rub::fuzz::write_input("part.inp", parts[1]);
  try {
    const rub::CalculixDeck d = rub::read_calculix_deck(deck);
    // Every set is found by its name as written, and holds each node once.
    for (const auto& [key, written] : d.set_names) {
      const auto* set = d.node_set(written);
      if (!set) __builtin_trap();
      std::vector<long long> sorted = *set;
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) __builtin_trap();
    }
  } catch (const rub::InputError&) {
  }
  return 0;
}
