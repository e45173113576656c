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

Eigen::MatrixXd reference_mass() {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(4, 4);
  m(0, 0) = 1.333333;
  m(1, 1) = m(2, 2) = 2.25;
  m(1, 2) = m(2, 1) = 0.125;
  m(3, 3) = 0.0625;
  return m;
}

void check_labels(const DofMap& dofs) {
  REQUIRE(dofs.size() == 4);
  CHECK(dofs.label(0) == "q7");
  CHECK(dofs.label(1) == "101.x");
  CHECK(dofs.label(2) == "101.y");
  CHECK(dofs.label(3) == "102.rz");
}

// An 8-column small-field card from its fields 1..9 (field 10 blank).
std::string card(std::initializer_list<std::string> fields) {
  std::string out;
  for (const auto& f : fields) {
    std::string padded = f;
    padded.resize(8, ' ');
    out += padded;
  }
  return out + "\n";
}

const std::string kHeader6 = card({"DMIG", "K", "0", "6", "2", "0", "", "", "2"});
const std::string kHeader1 = card({"DMIG", "K", "0", "1", "2", "0", "", "", "2"});

void check_error(const std::string& name, const std::string& text, int line,
                 const std::string& what, const std::string& matrix = "K") {
  const auto path = write_file(name, text);
  const std::string message = input_error_of([&] { read_dmig(path, matrix); });
  INFO(message);
  std::string where = name;
  if (line > 0) where.append(":").append(std::to_string(line));
  CHECK(contains(message, where.append(": ")));
  CHECK(contains(message, what));
}

}  // namespace

TEST_CASE("small-field and free-field DMIG: symmetric upper triangle and square") {
  const auto path = test::data_dir() / "chain4.pch";
  const DmigMatrix k = read_dmig(path, "kaax");  // names are case-insensitive
  check_labels(k.dofs);
  CHECK(Eigen::MatrixXd(k.matrix) == reference_stiffness());
  const DmigMatrix m = read_dmig(path, "MAAX");
  check_labels(m.dofs);
  CHECK(Eigen::MatrixXd(m.matrix) == reference_mass());
  CHECK(m.dofs[0].component.empty());  // scalar point 7 is a generalised coordinate
}

TEST_CASE("large-field DMIG with * continuations, lower triangle, another matrix between") {
  const auto path = test::data_dir() / "chain4_large.pch";
  const DmigMatrix k = read_dmig(path, "KAAX");
  check_labels(k.dofs);
  CHECK(Eigen::MatrixXd(k.matrix) == reference_stiffness());
  const DmigMatrix m = read_dmig(path, "MAAX");
  CHECK(Eigen::MatrixXd(m.matrix) == reference_mass());
  // The rectangular PAX is skipped when not asked for, refused when asked for.
  const std::string message = input_error_of([&] { read_dmig(path, "PAX"); });
  CHECK(contains(message, "chain4_large.pch:7: "));
  CHECK(contains(message, "IFO = 9"));
}

TEST_CASE("fields that run into each other are cut by column") {
  // C = 1 ends in column 56 and A = -1.25+5 starts in column 57; A of the
  // second entry (1.-3) ends in column 32, touching the next grid's field.
  const std::string text =
      kHeader6 +
      card({"DMIG", "K", "     101", "       1", "", "     101", "       1", "-1.25+5", ""}) +
      card({"", "     102", "       1", "    1.-3"}) +
      card({"DMIG", "K", "102", "1", "", "102", "1", "2.5+5"});
  const DmigMatrix k = read_dmig(write_file("touching.pch", text), "K");
  REQUIRE(k.matrix.rows() == 2);
  CHECK(k.matrix.coeff(0, 0) == -125000.0);
  CHECK(k.matrix.coeff(1, 0) == 1e-3);
  CHECK(k.matrix.coeff(0, 1) == 1e-3);
  CHECK(k.matrix.coeff(1, 1) == 250000.0);
}

TEST_CASE("bad DMIG files name the file and the line") {
  check_error("n1.pch", kHeader6, 0, "no DMIG matrix named 'X' (the file has: K)", "X");
  check_error("n2.pch", "$ nothing\n", 0, "the file has no DMIG cards");
  check_error("h1.pch", card({"DMIG", "K", "1", "1", "", "1", "1", "1.0"}), 1, "no header card");
  check_error("h2.pch", card({"DMIG", "K", "0", "3", "2", "0", "", "", "2"}), 1, "IFO = 3");
  check_error("h3.pch", card({"DMIG", "K", "0", "6", "3", "0", "", "", "2"}), 1, "TIN = 3");
  check_error("h4.pch", kHeader6 + kHeader6, 2, "a second header card");
  check_error("h5.pch", card({"DMIG", "K", "0", "x", "2"}), 1, "expected an integer");
  check_error("e1.pch", kHeader6, 1, "has no entries");
  check_error("c1.pch", kHeader6 + card({"DMIG", "K", "1", "7", "", "1", "1", "1.0"}), 2,
              "CJ (column component) = 7");
  check_error("c2.pch", kHeader6 + card({"DMIG", "K", "-1", "1", "", "1", "1", "1.0"}), 2,
              "GJ (column grid) = -1");
  check_error("v1.pch", kHeader6 + card({"DMIG", "K", "1", "1", "", "1", "1", "1.0Q"}), 2,
              "value '1.0Q': expected a real number");
  check_error("v2.pch", kHeader6 + card({"DMIG", "K", "1", "1", "", "1", "1", ""}), 2,
              "has no value A");
  check_error("v3.pch", kHeader6 + card({"DMIG", "K", "1", "1", "", "1", "1", "1.0", "2.0"}), 2,
              "imaginary part");
  check_error("v4.pch", kHeader6 + card({"DMIG", "K", "1", "1", "", "1", "1", "1.0+999"}), 2,
              "expected a real number");
  check_error("v5.pch", kHeader6 + card({"DMIG", "K", "1", "1", "", "", "1", "1.0"}), 2,
              "without its row grid");
  check_error("d1.pch",
              kHeader1 + card({"DMIG", "K", "1", "1", "", "1", "1", "1.0"}) +
                  card({"DMIG", "K", "1", "1", "", "1", "1", "2.0"}),
              3, "given twice (first on line 2)");
  check_error("s1.pch",
              kHeader6 + card({"DMIG", "K", "1", "1", "", "2", "1", "1.0"}) +
                  card({"DMIG", "K", "2", "1", "", "1", "1", "1.0"}),
              3, "gives both");
  {
    std::string cut = kHeader6 + card({"DMIG", "K", "1", "1", "", "1", "1", "12.5"});
    cut.pop_back();  // no line end after the value: "12.5" might have been "12.5+3"
    check_error("t1.pch", cut, 2, "looks truncated");
  }
  check_error("k2.pch",
              kHeader6 + card({"DMIG", "K", "1", "1", "", "1", "1", "1.0", "", "+C1"}) +
                  card({"DMIG", "K", "2", "1", "", "2", "1", "1.0"}),
              2, "field 10 '+C1' announces a continuation card, but none follows");
  check_error("k1.pch", "+C1     1       1\n" + kHeader6, 1, "continuation card");
  check_error("f1.pch", "DMIG,K,0,6,2,0,,,2,,,,\n", 1, "free-field card has 13 fields");
}

TEST_CASE("DMIG needs a matrix name") {
  const auto path = test::data_dir() / "chain4.pch";
  CHECK(contains(input_error_of([&] { read_dmig(path, " "); }), "needs the name"));
  CHECK(contains(input_error_of([&] { read_matrix_file(path); }), "needs the name"));
  CHECK(Eigen::MatrixXd(read_matrix_file(path, "KAAX")) == reference_stiffness());
}
