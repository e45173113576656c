// NASTRAN punch DMIG reader (libs/model/src/dmig.cpp). The matrix asked for is
// KAAX; the reader's name search and header checks see the other names too.
#include "harness.hpp"
#include "rub/model/error.hpp"
#include "rub/model/readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = rub::fuzz::write_input("input.pch", data, size);
  try {
    const rub::DmigMatrix m = rub::read_dmig(path, "KAAX");
    if (m.matrix.rows() != m.dofs.size() || m.matrix.cols() != m.dofs.size()) __builtin_trap();
  } catch (const rub::InputError&) {
  }
  return 0;
}
