#pragma once
// blade_history.csv for the transient job (private to libs/cases): the committed
// state of the Fig 3 blade law at every contact point of every stage whose blade
// law has a history (blade_history_file.hpp gives the format,
//   t,element,point,plastic_set,peak,tip_wear
// and its reader), rewritten whole (atomically) at every checkpoint and at the
// end of the run, so that a case's blade_law.history_file can start rubhb (or
// another rubtm run) from it.

#include <filesystem>
#include <vector>

#include "rub/cases/case.hpp"
#include "rub/elements/liner_law.hpp"
#include "rub/elements/tip_contact.hpp"
#include "rub/timedomain/marcher.hpp"

namespace rub::detail {

class BladeHistoryWriter {
 public:
  BladeHistoryWriter(const Case& c, std::filesystem::path file);
  bool active() const { return !stages_.empty(); }
  // The state at time t (the marcher's committed histories).
  void write(double t, const Marcher& marcher) const;

 private:
  struct Stage {
    int number;                  // the element's number in the case file
    std::size_t marcher_index;   // its index among the marcher's elements
    const TipContact* element;
    const LinerLaw* law;
  };
  std::filesystem::path file_;
  std::vector<Stage> stages_;
};

}  // namespace rub::detail
