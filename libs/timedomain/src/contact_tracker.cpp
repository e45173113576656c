// Contact points of the marcher's elements (see contact_tracker.hpp).

#include "contact_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "rub/model/error.hpp"

namespace rub::detail {

ContactTracker::ContactTracker(const std::vector<ElementSlot>& slots) : slots_(slots) {
  for (size_t i = 0; i < slots.size(); ++i) {
    const ElementSlot& s = slots[i];
    if (s.kind != SlotKind::nonlinear) continue;
    const auto* points = dynamic_cast<const ContactPoints*>(s.element);
    if (!points && s.traits.smooth) continue;
    const int count = points ? points->contact_points() : 1;
    RUB_DEMAND(count >= 0, "ContactPoints::contact_points() < 0");
    entries_.push_back({i, points, static_cast<Index>(names_.size()), count});
    for (int k = 0; k < count; ++k)
      names_.push_back(points ? points->contact_point_name(k) : std::string("contact"));
  }
  committed_.assign(names_.size(), 0);
  trial_.assign(names_.size(), 0);
  events_.assign(names_.size(), 0);
}

int ContactTracker::judge(const Step& step) {
  int changed = 0;
  for (const Entry& e : entries_) {
    const ElementSlot& s = slots_[e.slot];
    const std::span<unsigned char> states(trial_.data() + e.first, static_cast<size_t>(e.count));
    if (e.points)
      e.points->contact_states(step, s.q, s.v, s.committed.get(), states);
    else
      states[0] = s.active ? 1 : 0;
    for (int k = 0; k < e.count; ++k)
      changed += (states[size_t(k)] != 0) != (committed_[size_t(e.first + k)] != 0);
  }
  return changed;
}

void ContactTracker::commit(bool count) {
  if (count)
    for (size_t i = 0; i < committed_.size(); ++i)
      events_[i] += (trial_[i] != 0) != (committed_[i] != 0);
  committed_ = trial_;
}

void ContactTracker::reset_counts() { std::fill(events_.begin(), events_.end(), 0L); }

double ContactTracker::step_hint(const Step& step) const {
  double hint = std::numeric_limits<double>::infinity();
  for (const Entry& e : entries_) {
    if (!e.points) continue;
    const ElementSlot& s = slots_[e.slot];
    hint = std::min(hint, e.points->step_hint(step, s.q, s.v, s.committed.get()));
  }
  return hint;
}

void ContactTracker::counts(std::vector<ContactCount>* out) const {
  out->clear();
  for (const Entry& e : entries_)
    for (int k = 0; k < e.count; ++k) {
      const size_t i = static_cast<size_t>(e.first + k);
      out->push_back({e.slot, names_[i], events_[i]});
    }
}

long ContactTracker::total_events() const {
  long sum = 0;
  for (long n : events_) sum += n;
  return sum;
}

void ContactTracker::save(std::vector<double>* out) const {
  for (size_t i = 0; i < committed_.size(); ++i) {
    out->push_back(committed_[i] ? 1.0 : 0.0);
    out->push_back(static_cast<double>(events_[i]));
  }
}

void ContactTracker::load(const double* in) {
  // A checkpoint is outside input: a damaged one must not give negative or huge counts.
  for (size_t i = 0; i < committed_.size(); ++i) {
    const double state = in[2 * i], events = in[2 * i + 1];
    if (!(state == 0.0 || state == 1.0) || !(events >= 0.0 && events <= 1e15) ||
        events != std::floor(events))
      throw InputError("checkpoint: a contact point's state is out of range");
  }
  for (size_t i = 0; i < committed_.size(); ++i) {
    committed_[i] = in[2 * i] != 0.0 ? 1 : 0;
    trial_[i] = committed_[i];
    events_[i] = static_cast<long>(in[2 * i + 1]);
  }
}

}  // namespace rub::detail
