// NASTRAN OUTPUT4 reader, ASCII form (libs/model/src/op4.cpp). Inputs that look
// binary go to the binary reader (fuzz_op4_binary covers it on its own).
#include "harness.hpp"
#include "rub/model/error.hpp"
#include "rub/model/readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = rub::fuzz::write_input("input.op4", data, size);
  try {
    rub::read_op4(path, "");
    rub::read_op4(path, "KAAX");
  } catch (const rub::InputError&) {
  }
  return 0;
}
