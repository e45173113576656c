// CalculiX matrix-storage readers (libs/model/src/calculix.cpp): job.dof,
// job.sti and job.mas of one job through read_calculix_matrices. The input is
// the three files one after the other, split at lines `%%` (a missing part is
// an empty file).
#include <string>
#include <vector>

#include "harness.hpp"
#include "rub/model/calculix.hpp"
#include "rub/model/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = rub::fuzz::split_parts(rub::fuzz::as_text(data, size), 3);
  const char* names[] = {"job.dof", "job.sti", "job.mas"};
  for (int i = 0; i < 3; ++i) rub::fuzz::write_input(names[i], parts[i]);
  try {
    const rub::CalculixMatrices m = rub::read_calculix_matrices(rub::fuzz::scratch_dir() / "job");
    const auto n = static_cast<rub::Index>(m.dofs.size());
    // The reader promises both matrices n x n and exactly symmetric (mirrored).
    if (n < 1) __builtin_trap();
    for (const rub::SparseMatrix* a : {&m.stiffness, &m.mass}) {
      if (a->rows() != n || a->cols() != n) __builtin_trap();
      const rub::SparseMatrix t = a->transpose();
      if (a->nonZeros() != t.nonZeros() || (*a - t).norm() != 0.0) __builtin_trap();
    }
  } catch (const rub::InputError&) {
  }
  return 0;
}
