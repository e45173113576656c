#include <doctest/doctest.h>

#include "model_test_support.hpp"
#include "rub/model/readers.hpp"

using namespace rub;
using rub::test::contains;
using rub::test::input_error_of;
using rub::test::write_file;

namespace {

// The 4-DOF reference stiffness of tests/model/data (dense, for comparisons).
Eigen::MatrixXd reference_stiffness() {
  Eigen::MatrixXd k(4, 4);
  k << 4000, -1000, 0, 0,            //
      -1000, 350000, 12.5, -125000,  //
      0, 12.5, 275000, 0.001,        //
      0, -125000, 0.001, 125000.5;
  return k;
}

// Message of reading `text` as file `name`.
std::string error_reading(const std::string& name, const std::string& text) {
  const auto path = write_file(name, text);
  return input_error_of([&] { read_matrix_market(path); });
}

// The message names the file and the line, and says what was expected.
void check_error(const std::string& message, const std::string& name, int line,
                 const std::string& what) {
  INFO(message);
  CHECK(contains(message, name + ":" + std::to_string(line) + ": "));
  CHECK(contains(message, what));
}

const std::string kCoord = "%%MatrixMarket matrix coordinate real general\n";
const std::string kSym = "%%MatrixMarket matrix coordinate real symmetric\n";

}  // namespace

TEST_CASE("a symmetric coordinate file fills the other triangle exactly") {
  const SparseMatrix k = read_matrix_market(test::data_dir() / "chain4_k.mtx");
  REQUIRE(k.rows() == 4);
  REQUIRE(k.cols() == 4);
  CHECK(Eigen::MatrixXd(k) == reference_stiffness());
  CHECK(k.nonZeros() == 12);
}

TEST_CASE("an array file is read column by column") {
  const SparseMatrix m = read_matrix_market(test::data_dir() / "chain4_m.mtx");
  REQUIRE(m.rows() == 4);
  CHECK(m.coeff(0, 0) == 1.333333);
  CHECK(m.coeff(1, 2) == 0.125);
  CHECK(m.coeff(2, 1) == 0.125);
  CHECK(m.coeff(3, 3) == 0.0625);
  CHECK(m.nonZeros() == 6);  // zeros of the array are not stored
}

TEST_CASE("symmetric arrays, integer fields, rectangular general matrices") {
  // Symmetric array: lower triangle column by column: (1,1) (2,1) (3,1) (2,2) (3,2) (3,3).
  auto a = read_matrix_market(write_file(
      "sym_array.mtx", "%%MatrixMarket matrix array real symmetric\n3 3\n1\n2\n3\n4\n5\n6\n"));
  Eigen::MatrixXd expected(3, 3);
  expected << 1, 2, 3, 2, 4, 5, 3, 5, 6;
  CHECK(Eigen::MatrixXd(a) == expected);
  auto b = read_matrix_market(write_file(
      "int.mtx",
      "%%matrixmarket MATRIX Coordinate INTEGER general\r\n2 3 2\r\n1 3 -7\r\n2 1 4\r\n"));
  CHECK(b.rows() == 2);
  CHECK(b.cols() == 3);
  CHECK(b.coeff(0, 2) == -7.0);
  CHECK(b.coeff(1, 0) == 4.0);
  auto c = read_matrix_market(write_file("empty.mtx", kCoord + "2 2 0\n"));
  CHECK(c.nonZeros() == 0);
}

TEST_CASE("a bad banner is an error on line 1") {
  check_error(
      error_reading("b1.mtx", "%MatrixMarket matrix coordinate real general\n1 1 1\n1 1 1\n"),
      "b1.mtx", 1, "expected the banner");
  check_error(error_reading("b2.mtx", "%%MatrixMarket matrix coordinate complex general\n"),
              "b2.mtx", 1, "expected 'real' or 'integer'");
  check_error(error_reading("b3.mtx", "%%MatrixMarket matrix coordinate real hermitian\n"),
              "b3.mtx", 1, "expected 'general' or 'symmetric'");
  check_error(error_reading("b4.mtx", "%%MatrixMarket matrix sparse real general\n"), "b4.mtx", 1,
              "expected 'coordinate' or 'array'");
  check_error(error_reading("b5.mtx", ""), "b5.mtx", 1, "empty");
}

TEST_CASE("a wrong size line is an error on its line") {
  check_error(error_reading("s1.mtx", kCoord + "% c\n3 3\n"), "s1.mtx", 3,
              "expected 'rows columns entries'");
  check_error(error_reading("s2.mtx", kCoord + "3 x 1\n"), "s2.mtx", 2,
              "expected a positive integer");
  check_error(error_reading("s3.mtx", kCoord + "0 3 1\n"), "s3.mtx", 2, "must be 1..");
  check_error(error_reading("s4.mtx", kCoord + "2 2 5\n"), "s4.mtx", 2, "more than rows x columns");
  check_error(error_reading("s5.mtx", kSym + "2 3 1\n"), "s5.mtx", 2, "must be square");
  check_error(error_reading("s6.mtx", kCoord + "% only comments\n\n"), "s6.mtx", 3,
              "ends before the size line");
}

TEST_CASE("an entry index out of range is an error on its line") {
  check_error(error_reading("r1.mtx", kCoord + "2 2 2\n1 1 1.0\n3 1 1.0\n"), "r1.mtx", 4,
              "row index 3 out of range 1..2");
  check_error(error_reading("r2.mtx", kCoord + "2 2 1\n1 0 1.0\n"), "r2.mtx", 3,
              "column index 0 out of range");
  check_error(error_reading("r3.mtx", kCoord + "2 2 1\n1.5 1 1.0\n"), "r3.mtx", 3,
              "expected an integer");
}

TEST_CASE("too few and too many entries are errors") {
  check_error(error_reading("n1.mtx", kCoord + "2 2 3\n1 1 1.0\n2 2 1.0\n"), "n1.mtx", 4,
              "ends after 2 of the 3 entries");
  check_error(error_reading("n2.mtx", kCoord + "2 2 1\n1 1 1.0\n\n2 2 1.0\n"), "n2.mtx", 5,
              "more entries than the 1 declared");
  check_error(error_reading("n3.mtx", "%%MatrixMarket matrix array real general\n2 1\n1\n"),
              "n3.mtx", 3, "ends after 1 of the 2");
  check_error(
      error_reading("n4.mtx", "%%MatrixMarket matrix array real symmetric\n2 2\n1\n2\n3\n4\n"),
      "n4.mtx", 6, "more entries than the 3 declared");
  check_error(error_reading("n5.mtx", kCoord + "2 2 1\n1 1\n"), "n5.mtx", 3,
              "expected 'row column value'");
}

TEST_CASE("a non-number and non-finite values are errors") {
  check_error(error_reading("v1.mtx", kCoord + "2 2 1\n1 1 1.0x\n"), "v1.mtx", 3,
              "'1.0x': expected a real number");
  check_error(error_reading("v2.mtx", kCoord + "2 2 2\n1 1 1\n2 2 nan\n"), "v2.mtx", 4,
              "must be finite");
  check_error(error_reading("v3.mtx", kCoord + "2 2 1\n1 1 -inf\n"), "v3.mtx", 3, "must be finite");
  check_error(error_reading("v4.mtx", kCoord + "2 2 1\n1 1 1e999\n"), "v4.mtx", 3,
              "expected a real number");
  check_error(
      error_reading("v5.mtx", "%%MatrixMarket matrix coordinate integer general\n1 1 1\n1 1 2.5\n"),
      "v5.mtx", 3, "expected an integer");
}

TEST_CASE("an upper-triangle entry in a symmetric file is an error") {
  check_error(error_reading("u1.mtx", kSym + "2 2 2\n1 1 1\n1 2 0.5\n"), "u1.mtx", 4,
              "above the diagonal");
}

TEST_CASE("a duplicate entry is an error naming both lines") {
  const auto message = error_reading("d1.mtx", kCoord + "2 2 3\n1 2 1\n2 2 1\n1 2 3\n");
  check_error(message, "d1.mtx", 5, "entry (1, 2) appears twice");
  CHECK(contains(message, "first on line 3"));
}

TEST_CASE("a last line without a line end (a truncated file) is an error") {
  check_error(error_reading("t1.mtx", kCoord + "2 2 1\n1 1 12500"), "t1.mtx", 3, "looks truncated");
  // A final comment or blank line without a line end is harmless.
  const auto path = write_file("t2.mtx", kCoord + "2 2 1\n1 1 12500\n% end");
  CHECK(read_matrix_market(path).coeff(0, 0) == 12500.0);
}

TEST_CASE("a missing file is an error naming it") {
  const auto message = input_error_of([] { read_matrix_market("/nonexistent/k.mtx"); });
  CHECK(contains(message, "/nonexistent/k.mtx: cannot open file"));
}
