// NASTRAN OUTPUT4 reader, binary form (libs/model/src/op4_binary.cpp): Fortran
// unformatted records in either byte order, 32- or 64-bit words.
#include "harness.hpp"
#include "op4_detail.hpp"
#include "rub/model/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto matrices =
        rub::detail::read_op4_binary("input.op4", std::string(rub::fuzz::as_text(data, size)));
    for (const auto& m : matrices)
      if (m.matrix.rows() < 1 || m.matrix.cols() < 1) __builtin_trap();
  } catch (const rub::InputError&) {
  }
  return 0;
}
