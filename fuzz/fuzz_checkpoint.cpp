// rubtm checkpoints (libs/cases/src/checkpoint.cpp, then Marcher::restore and
// a short march from the restored state), on a forced gap oscillator with a
// history-free contact element and a dashpot, as --restart does.
#include "checkpoint.hpp"
#include "harness.hpp"
#include "rub/cases/case.hpp"
#include "rub/model/error.hpp"

namespace {

const char* const kCase = R"(title = "gap oscillator"
[model]
mass = [[1.0]]
stiffness = [[1.0]]
dofs = ["q1"]
[speed]
omega = 1.1
[[element]]
type = "gap_spring"
dof = "q1"
gap = 1.0
stiffness = 4.0
[[element]]
type = "dashpot"
dof = "q1"
c = 0.05
[[element]]
type = "harmonic_force"
dof = "q1"
amplitude = 0.5
[timedomain]
duration = 2.0
dt_max = 0.02
[output]
interval = 0.05
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const rub::Case c = [] {
    rub::LoadOptions o;
    o.purpose = rub::CasePurpose::transient;
    o.output_dir = rub::fuzz::scratch_dir() / "out";
    return rub::load_case_text(kCase, rub::fuzz::scratch_dir() / "case.toml", o);
  }();
  try {
    const rub::detail::Checkpoint ck =
        rub::detail::decode_checkpoint(rub::fuzz::as_text(data, size), "checkpoint.bin");
    rub::Marcher marcher(*c.model, c.all_elements(), *c.schedule, c.timedomain);
    marcher.restore(ck.state);
    const double t = marcher.time();
    if (!(t >= 0.0 && t <= c.duration)) return 0;  // the job refuses these
    marcher.advance_to(std::min(c.duration, t + 0.1));
  } catch (const rub::InputError&) {
  }
  return 0;
}
