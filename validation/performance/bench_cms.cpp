// Craig-Bampton reduction benchmark, one model per process (so that the peak
// memory is the model's): reads a CalculiX matrix-storage job, reduces it onto
// the given boundary nodes with m interface modes (CHOLMOD + Spectra), and, as
// the reference run, computes the same number of lowest modes of the full model
// with the toolkit's modal_analysis (Eigen's SimplicialLDLT + Spectra). Prints
// one line of figures; validation/performance/bench_cms.py drives it over the
// models and mesh sizes and prints the table. Never asserts a time.
//
//   bench_cms JOB NODE[,NODE...] M [reference]
#include <sys/resource.h>

#include <cstdio>
#include <sstream>
#include <string>

#include "rub/model/calculix.hpp"
#include "rub/model/craig_bampton.hpp"
#include "rub/model/modal.hpp"
#include "rub/model/stopwatch.hpp"

namespace {

double peak_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: bench_cms JOB NODE[,NODE...] M [reference]\n");
    return 2;
  }
  const bool reference = argc > 4 && std::string(argv[4]) == "reference";
  rub::Stopwatch read;
  const rub::CalculixMatrices m = rub::read_calculix_matrices(argv[1]);
  const double read_s = read.wall_s(), read_cpu = read.cpu_s(), read_mb = peak_mb();
  const int modes = std::stoi(argv[3]);
  rub::Stopwatch work;
  double check = 0.0;
  if (reference) {
    rub::ModalOptions o;
    o.modes = modes;
    o.dense_limit = 0;
    const rub::Modes full = rub::modal_analysis(m.mass, m.stiffness, o);
    check = full.frequency_hz(0);
  } else {
    std::vector<rub::Index> boundary;
    std::stringstream nodes(argv[2]);
    for (std::string id; std::getline(nodes, id, ',');)
      for (const char* c : {"x", "y", "z"})
        if (const auto row = m.dofs.find(id, c)) boundary.push_back(*row);
    rub::CraigBamptonOptions o;
    o.modes = modes;
    const rub::CraigBamptonReduction r = rub::craig_bampton(m.mass, m.stiffness, boundary, o);
    check = r.size();
  }
  std::printf("dofs %ld nonzeros %ld read_s %.3f read_cpu_s %.3f read_peak_mb %.1f %s_s %.3f %s_cpu_s %.3f peak_mb %.1f check %.10g\n",
              static_cast<long>(m.stiffness.rows()), static_cast<long>(m.stiffness.nonZeros()), read_s, read_cpu,
              read_mb, reference ? "reference" : "reduce", work.wall_s(), reference ? "reference" : "reduce",
              work.cpu_s(), peak_mb(), check);
  return 0;
}
