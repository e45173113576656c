#pragma once
// What rubhb does with a case that is not periodic in the rotor angle (private to
// libs/cases; issue 16 item 4, issue 10 item 6). Harmonic balance samples one
// base period (nu revolutions) at a constant speed, so:
//   - an element that is not periodic (Traits::periodic; the reason and the key
//     from periodicity.hpp) is replaced by its frozen copy when it has one (a
//     liner frozen at its given wear; a casing profile held at [harmonic]
//     freeze_time), else refused;
//   - without a [harmonic] speed range, a [speed] schedule that is not constant
//     is refused (with a range, rubhb takes each point's speed and the schedule
//     does not enter);
//   - every frozen state becomes a note (summary.json "notes", stderr once).
// Refusals are InputErrors naming the file and line of the element (or [speed]),
// the element, the key and what to do (exit 2).

#include <optional>
#include <string>
#include <vector>

#include "rub/cases/case.hpp"

namespace rub::detail {

// element_locations[i]: "case.toml:12:1" of [[element]] i; speed_location: of [speed].
void make_periodic_for_harmonic(Case* c, std::optional<double> freeze_time,
                                const std::vector<std::string>& element_locations,
                                const std::string& speed_location);

}  // namespace rub::detail
