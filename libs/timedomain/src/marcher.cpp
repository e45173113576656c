#include "rub/timedomain/marcher.hpp"

#include "rub/model/error.hpp"

namespace rub {

struct Marcher::Impl {};

void MarcherOptions::validate() const {}
std::string MarcherSummary::brief() const { return status; }

Marcher::Marcher(const LinearModel&, std::vector<const Element*>, const SpeedSchedule&,
                 MarcherOptions) {
  throw InputError("the time marcher is not available yet");
}
Marcher::~Marcher() = default;

}  // namespace rub
