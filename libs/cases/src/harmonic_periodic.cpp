// rubhb on periodic problems only (harmonic_periodic.hpp).

#include "harmonic_periodic.hpp"

#include <cmath>
#include <sstream>

#include "rub/elements/periodicity.hpp"
#include "rub/model/error.hpp"

namespace rub::detail {

void make_periodic_for_harmonic(Case* c, std::optional<double> freeze_time,
                                const std::vector<std::string>& element_locations,
                                const std::string& speed_location) {
  const int nu = c->harmonic.nu;
  if (!c->harmonic.is_continuation() && !c->schedule->constant())
    throw InputError(speed_location + ": [speed] " + c->schedule->describe() +
                     ": rubhb needs a constant speed (harmonic balance is a steady state at one "
                     "speed); give schedule = \"constant\", or a speed range in [harmonic] "
                     "(from_hz/to_hz, from_omega/to_omega or from_rpm/to_rpm)");
  for (std::size_t i = 0; i < c->elements.size(); ++i) {
    const std::string at = i < element_locations.size() ? element_locations[i] + ": " : "";
    const Element* e = c->elements[i].get();
    const auto* freeze = dynamic_cast<const HarmonicFreeze*>(e);
    if (!e->traits().periodic) {
      const std::string reason = freeze ? freeze->aperiodic_reason(nu) : std::string();
      if (freeze && reason.empty()) {
        // Periodic over the nu revolutions of the base period (a fractional order).
      } else if (auto frozen = freeze ? freeze->frozen(freeze_time) : nullptr) {
        c->elements[i] = std::move(frozen);
        e = c->elements[i].get();
        freeze = dynamic_cast<const HarmonicFreeze*>(e);
      } else {
        const bool timed = freeze && !freeze_time && freeze->frozen(0.0) != nullptr;
        throw InputError(
            at + (reason.empty() ? e->describe() + " is not periodic in the rotor angle" : reason) +
            "; harmonic balance needs every element periodic in the rotor angle" +
            (timed ? "; give [harmonic] freeze_time = T (s) to hold it at its state at T" : ""));
      }
    }
    if (freeze) {
      const std::string note = freeze->frozen_note();
      if (!note.empty()) c->notes.push_back(note);
    }
  }
  for (const auto& d : c->damping)
    RUB_DEMAND(d->traits().periodic, "damping elements are periodic");
}

}  // namespace rub::detail
