#pragma once
// HarmonicFreeze: the optional capability of an element that harmonic balance
// cannot take as it is (issue 16 item 4, PHYSICS.md 11(g)). Harmonic balance
// samples one period of the rotor angle at a constant speed, so every element must
// be periodic in theta (Traits::periodic). An element that moves in time on its own
// (a casing profile that advances, grows or turns at its own speed; a wearing
// liner; a force tabulated in time) reports which key makes it so, and may offer a
// frozen copy that is periodic: a profile held at its state at a given time, a
// liner frozen at its given wear. An element that is periodic may still freeze
// something harmonic balance cannot follow (a frozen liner removes nothing): it
// says so in frozen_note() for the run's notes.
//
// The case loader (libs/cases, rubhb) uses it: an element with a reason and no
// frozen copy is an input error naming the element and the key (exit 2).

#include <memory>
#include <optional>
#include <string>

#include "rub/elements/element.hpp"

namespace rub {

class HarmonicFreeze {
 public:
  virtual ~HarmonicFreeze() = default;

  // Why the force is not periodic over `revolutions` rotor revolutions at a
  // constant speed (the harmonic-balance base period: [harmonic] nu), naming the
  // key: "[element 3] profiles[1].rate = 0.001: the profile grows in time".
  // Empty when it is periodic.
  virtual std::string aperiodic_reason(int revolutions) const = 0;

  // A periodic copy for harmonic balance, held at its state at time `t` (s)
  // when given (its frozen_note() says what was frozen). Null when no frozen
  // state makes sense, or it needs a time and none was given.
  virtual std::unique_ptr<Element> frozen(std::optional<double> t) const = 0;

  // What harmonic balance takes as frozen in this (periodic) element, for the
  // run's notes ("the liner is a surface at the wear of ...", "profiles held at
  // t = 0.2 s"); empty: nothing.
  virtual std::string frozen_note() const { return {}; }
};

}  // namespace rub
