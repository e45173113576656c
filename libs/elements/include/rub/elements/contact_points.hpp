#pragma once
// ContactPoints: an optional capability of elements with several contact points
// (a stage of N blades with P tip points each; a centreline snub has one), so
// that solvers and writers see every contact open and close, not one event per
// element:
//  - the marcher limits a step in which any point opens or closes to dt_event
//    and counts contact_events per point;
//  - writers record contacts per revolution (the paper's Fig 13) and per-point
//    probes;
//  - an element may ask for a shorter step than its smoothness alone needs (a
//    blade point cutting a liner wants about one cell transit per step).
// Solvers find it with dynamic_cast<const ContactPoints*>; an element without it
// counts as one contact point that is in contact when its Jacobian is non-zero.

#include <limits>
#include <span>
#include <string>

#include "rub/elements/element.hpp"

namespace rub {

class ContactPoints {
 public:
  virtual ~ContactPoints() = default;

  // Number of contact points (blades x points per blade).
  virtual int contact_points() const = 0;

  // Name of point i for outputs ("blade3.TE"); i in [0, contact_points()).
  virtual std::string contact_point_name(int i) const = 0;

  // Writes 1 into in_contact[i] for every point i in contact at step.to (given
  // q, v there and the history committed at step.from, as for Element::probe),
  // 0 otherwise. in_contact has contact_points() entries. Does not allocate.
  virtual void contact_states(const Step& step, ConstVec q, ConstVec v, const History* committed,
                              std::span<unsigned char> in_contact) const = 0;

  // The longest next step (s) the element wants, judged at the end of the last
  // accepted step (step.to, q, v there, `committed` the history just committed);
  // +infinity when it has no wish. A hint, not a limit that makes results
  // correct: Status::retry stays the safety net.
  virtual double step_hint(const Step& step, ConstVec q, ConstVec v,
                           const History* committed) const {
    (void)step, (void)q, (void)v, (void)committed;
    return std::numeric_limits<double>::infinity();
  }
};

}  // namespace rub
