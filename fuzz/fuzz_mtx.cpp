// Matrix Market reader (libs/model/src/matrix_market.cpp).
#include "harness.hpp"
#include "rub/model/error.hpp"
#include "rub/model/readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = rub::fuzz::write_input("input.mtx", data, size);
  try {
    const rub::SparseMatrix m = rub::read_matrix_market(path);
    if (m.rows() < 1 || m.cols() < 1) __builtin_trap();  // the reader promises a real matrix
  } catch (const rub::InputError&) {
  }
  return 0;
}
