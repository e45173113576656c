#pragma once
// Private to libs/model: the binary OUTPUT4 reader used by read_op4 (op4.cpp).

#include <string>
#include <vector>

#include "rub/model/linear_model.hpp"

namespace rub::detail {

struct Op4Matrix {
  std::string name;
  SparseMatrix matrix;
};

// Every matrix of a binary OUTPUT4 file (Fortran unformatted records, either
// byte order, 32- or 64-bit words); `bytes` is the whole file. Throws
// InputError "file: byte N: what was expected".
std::vector<Op4Matrix> read_op4_binary(const std::string& file, const std::string& bytes);

}  // namespace rub::detail
