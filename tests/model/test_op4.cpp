#include <doctest/doctest.h>

#include "model_test_support.hpp"
#include "rub/model/readers.hpp"

using namespace rub;
using rub::test::contains;
using rub::test::input_error_of;
using rub::test::write_file;

namespace {

Eigen::MatrixXd reference_stiffness() {
  Eigen::MatrixXd k(4, 4);
  k << 4000, -1000, 0, 0,            //
      -1000, 350000, 12.5, -125000,  //
      0, 12.5, 275000, 0.001,        //
      0, -125000, 0.001, 125000.5;
  return k;
}

// Header of a 2 x 2 double-precision matrix K in 1P,3E23.16.
const std::string kHeader = "       2       2       6       2K       1P,3E23.16\n";
// Values right-justified in 23 columns, as 1P,3E23.16 writes them.
std::string v23(std::initializer_list<const char*> values) {
  std::string out;
  for (const char* v : values) out += std::string(23 - std::string(v).size(), ' ') + v;
  return out + "\n";
}

const std::string kEnd = "       3       1       1\n 1.4142135623730951E+00\n";

void check_error(const std::string& name, const std::string& text, int line,
                 const std::string& what) {
  const auto path = write_file(name, text);
  const std::string message = input_error_of([&] { read_op4(path); });
  INFO(message);
  std::string where = name;
  if (line > 0) where.append(":").append(std::to_string(line));
  CHECK(contains(message, where.append(": ")));
  CHECK(contains(message, what));
}

std::string detail_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("dense OUTPUT4: double precision E format and single precision D format") {
  const auto path = test::data_dir() / "chain4.op4";
  CHECK(Eigen::MatrixXd(read_op4(path)) == reference_stiffness());  // first matrix
  CHECK(Eigen::MatrixXd(read_op4(path, "kaa")) == reference_stiffness());
  const SparseMatrix m = read_op4(path, "MAA");
  CHECK(m.coeff(0, 0) == 1.333333);
  CHECK(m.coeff(2, 1) == 0.125);
  CHECK(m.coeff(3, 3) == 0.0625);
  CHECK(m.nonZeros() == 6);
}

TEST_CASE("sparse OUTPUT4: non-BIGMAT and BIGMAT strings") {
  const auto path = test::data_dir() / "chain4_sparse.op4";
  CHECK(Eigen::MatrixXd(read_op4(path, "KAA")) == reference_stiffness());
  CHECK(Eigen::MatrixXd(read_op4(path, "MAA")) ==
        Eigen::MatrixXd(read_op4(test::data_dir() / "chain4.op4", "MAA")));
}

TEST_CASE("values that run into each other and exponent-less numbers") {
  const std::string text = kHeader + "       1       1       2\n" +
                           " 1.0000000000000000E+03-5.0000000000000000-100\n" +
                           "       2       2       1\n" + "   2.5000000000000000+3\n" + kEnd;
  const SparseMatrix k = read_op4(write_file("touch.op4", text));
  CHECK(k.coeff(0, 0) == 1000.0);
  CHECK(k.coeff(1, 0) == -5e-100);
  CHECK(k.coeff(1, 1) == 2500.0);
  CHECK(k.coeff(0, 1) == 0.0);
}

TEST_CASE("bad OUTPUT4 files name the file and the line") {
  check_error("e.op4", "", 1, "empty");
  check_error("h1.op4", "       2       x       6       2K       1P,3E23.16\n", 1,
              "NROW 'x' (columns 9-16): expected an integer");
  check_error("h2.op4", "       2       2       6       3K       1P,3E23.16\n", 1, "TYPE = 3");
  check_error("h3.op4", "       2       2       6       2K       1P,3X23.16\n", 1,
              "expected a Fortran format");
  check_error("h4.op4", "       0       2       6       2K       1P,3E23.16\n", 1, "NCOL = 0");
  check_error("t1.op4", kHeader + "       1       1       2\n 1.0E+00\n", 3, "value 2 of the line");
  check_error("t2.op4", kHeader + "       1       1       2\n", 2,
              "the file ends inside matrix 'K'");
  check_error("r1.op4", kHeader + "       1       2       2\n" + v23({"1.0E+00", "2.0E+00"}) + kEnd,
              2, "rows 2..3 of column 1 out of range 1..2");
  check_error("c1.op4", kHeader + "       4       1       1\n 1.0E+00\n" + kEnd, 2, "ICOL = 4");
  check_error("c2.op4",
              kHeader + "       2       1       1\n 1.0E+00\n" +
                  "       1       1       1\n 1.0E+00\n" + kEnd,
              4, "columns must increase");
  check_error("v1.op4", kHeader + "       1       1       1\n 1.0E+0x\n" + kEnd, 3,
              "expected a real number");
  check_error("v2.op4", kHeader + "       1       1       1\n                    nan\n" + kEnd, 3,
              "expected a real number");
  check_error("v3.op4", kHeader + "       1       1       1\n" + v23({"1.0E+00", "2.0E+00"}) + kEnd,
              3, "more than the 1 values");
  check_error("s1.op4", kHeader + "       1       0       3\n      131073\n 1.0E+00\n" + kEnd, 3,
              "expected a positive multiple of 2");
  check_error(
      "s2.op4",
      kHeader + "       1       0       6\n      196609\n 1.0E+00\n      196609\n 1.0E+00\n" + kEnd,
      5, "overlap");
  {
    const auto p = write_file("n1.op4", kHeader + kEnd);
    CHECK(contains(input_error_of([&] { read_op4(p, "X"); }),
                   "no OUTPUT4 matrix named 'X' (the file has: K)"));
  }
  const auto binary = write_file("b.op4", std::string("\x18\0\0\0\x02\0\0\0", 8));
  CHECK(contains(input_error_of([&] { read_op4(binary); }),
                 "b.op4: byte 0: record of 24 bytes runs past the end"));
}

TEST_CASE("binary OUTPUT4: little/big endian, 32/64-bit, dense, sparse, BIGMAT, single") {
  const auto little = test::data_dir() / "chain4_bin.op4";
  CHECK(Eigen::MatrixXd(read_op4(little, "KAA")) == reference_stiffness());
  const SparseMatrix m_ascii = read_op4(test::data_dir() / "chain4.op4", "MAA");
  CHECK(Eigen::MatrixXd(read_op4(little, "MAA")) == Eigen::MatrixXd(m_ascii));
  const auto big = test::data_dir() / "chain4_bin_be.op4";
  CHECK(Eigen::MatrixXd(read_op4(big, "KAA")) == reference_stiffness());
  // Single precision: the float nearest each value.
  const SparseMatrix m_single = read_op4(big, "MAA");
  CHECK(m_single.coeff(0, 0) == static_cast<double>(1.333333f));
  CHECK(m_single.coeff(2, 1) == 0.125);
  CHECK(m_single.nonZeros() == m_ascii.nonZeros());
  // 64-bit words (8-byte integers, 16-byte name), sparse strings.
  const auto wide = test::data_dir() / "chain4_bin64.op4";
  CHECK(Eigen::MatrixXd(read_op4(wide, "KAA")) == reference_stiffness());
  CHECK(Eigen::MatrixXd(read_op4(wide, "MAA")) == Eigen::MatrixXd(m_ascii));
}

TEST_CASE("bad binary OUTPUT4 files name the byte") {
  const std::string bytes = detail_bytes(test::data_dir() / "chain4_bin.op4");
  // Cut inside the second record.
  std::string cut = bytes.substr(0, 40);
  std::string message = input_error_of([&] { read_op4(write_file("cut.op4", cut)); });
  CHECK(contains(message, "cut.op4: byte 32: record of 28 bytes runs past the end"));
  // A wrong closing record length.
  std::string bad = bytes;
  bad[28] = 0x1d;
  message = input_error_of([&] { read_op4(write_file("close.op4", bad)); });
  CHECK(contains(message, "close.op4: byte 28: the record's closing length differs"));
  // TYPE 3 (complex) in the header.
  bad = bytes;
  bad[16] = 3;
  message = input_error_of([&] { read_op4(write_file("complex.op4", bad)); });
  CHECK(contains(message, "complex.op4: byte 0: matrix KAA: TYPE = 3"));
}
