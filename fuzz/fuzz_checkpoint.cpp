// rubtm checkpoints (libs/cases/src/checkpoint.cpp, then Marcher::restore and
// a short march from the restored state), on a forced gap oscillator with a
// history-free contact element and a dashpot, as --restart does.
#include "checkpoint.hpp"
#include "gap_oscillator_case.hpp"
#include "harness.hpp"
#include "rub/cases/case.hpp"
#include "rub/model/error.hpp"

namespace {

const std::string kCase =
    rub::test::gap_oscillator_case("duration = 2.0\ndt_max = 0.02\n", "interval = 0.05\n");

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
