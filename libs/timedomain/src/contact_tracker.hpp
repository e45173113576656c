#pragma once
// ContactTracker: the marcher's view of every contact point (issue 9 item 5).
//
// Tracks the contact state of each contact point of the non-linear elements that
// have them: an element with the ContactPoints capability
// (rub/elements/contact_points.hpp) has contact_points() points, each judged by
// its contact_states(); a non-smooth element without it is one point, in contact
// when its Jacobian is non-zero (ElementSlot::active). Smooth elements without
// the capability have no contact points.
// After a converged step judge() compares the points' states at the step end with
// those committed at its start and returns how many opened or closed (the step's
// contact events, which the step control limits and for which the error estimate
// takes the kink constant); commit() counts them per point on acceptance. The
// elements' step hints (ContactPoints::step_hint) are collected after each
// accepted step. Nothing here allocates after setup.

#include <limits>
#include <string>
#include <vector>

#include "linear_part.hpp"
#include "rub/elements/contact_points.hpp"
#include "rub/timedomain/marcher.hpp"

namespace rub::detail {

class ContactTracker {
 public:
  // Finds the contact points of the slots' elements (slots must outlive this).
  explicit ContactTracker(const std::vector<ElementSlot>& slots);

  // Total number of points.
  Index size() const { return static_cast<Index>(committed_.size()); }

  // The trial states at the slots' latest evaluation (their q, v, committed
  // history; `step` the step that evaluation ended). Returns the number of points
  // whose state differs from the committed one.
  int judge(const Step& step);
  // Trial states become the committed ones; with count, their changes are added
  // to the per-point event counts.
  void commit(bool count);
  // Clears the event counts (set_state).
  void reset_counts();

  // The smallest step hint of the elements with ContactPoints at their latest
  // evaluation (call after the step is accepted and histories committed; `step`
  // the accepted step); +infinity when none has a wish.
  double step_hint(const Step& step) const;

  // Per-point event counts, as MarcherSummary reports them.
  void counts(std::vector<ContactCount>* out) const;
  long total_events() const;

  // Checkpoint: committed states and counts (2 numbers per point).
  void save(std::vector<double>* out) const;
  // Reads what save() wrote from in[0 .. 2 size()).
  void load(const double* in);

 private:
  struct Entry {
    size_t slot;
    const ContactPoints* points;  // null: one point, in contact when the slot is active
    Index first;                  // index of its first point
    int count;
  };
  const std::vector<ElementSlot>& slots_;
  std::vector<Entry> entries_;
  std::vector<unsigned char> committed_, trial_;
  std::vector<long> events_;
  std::vector<std::string> names_;
};

}  // namespace rub::detail
