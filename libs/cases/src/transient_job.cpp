#include "rub/cases/transient_job.hpp"

namespace rub {

TransientJobResult run_transient_job(const Case&, const TransientJobOptions&) {
  TransientJobResult r;
  r.summary.status = "not available";
  r.summary.message = "the time marcher is not available yet; nothing was run";
  r.exit_code = 1;
  return r;
}

}  // namespace rub
