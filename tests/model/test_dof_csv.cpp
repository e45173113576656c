#include <doctest/doctest.h>

#include "model_test_support.hpp"
#include "rub/model/readers.hpp"

using namespace rub;
using rub::test::contains;
using rub::test::input_error_of;
using rub::test::write_file;

namespace {

const std::string kHeader = "index,node,component,partition\n";

void check_error(const std::string& name, const std::string& text, int line,
                 const std::string& what) {
  const auto path = write_file(name, text);
  const std::string message = input_error_of([&] { read_dof_csv(path); });
  INFO(message);
  CHECK(contains(message, name + ":" + std::to_string(line) + ": "));
  CHECK(contains(message, what));
}

}  // namespace

TEST_CASE("the DOF CSV gives labels and partitions in row order") {
  const DofMap dofs = read_dof_csv(test::data_dir() / "chain4_dofs.csv");
  REQUIRE(dofs.size() == 4);
  CHECK(dofs.label(0) == "q7");
  CHECK(dofs.label(1) == "101.x");
  CHECK(dofs.label(3) == "102.rz");
  CHECK(dofs[1].partition == Partition::rotor);
  CHECK(dofs[3].partition == Partition::casing);
  CHECK(dofs[0].partition == Partition::other);
}

TEST_CASE("rows may come in any order; blades, NASTRAN components, blanks") {
  const auto path = write_file("any_order.csv",
                               " Index , Node , Component , Partition \r\n"
                               "3, tip, 2, blade_2\n"
                               "\n"
                               "1,disk,X,rotor\n"
                               "2,q4,q,\n");
  const DofMap dofs = read_dof_csv(path);
  REQUIRE(dofs.size() == 3);
  CHECK(dofs.label(0) == "disk.x");
  CHECK(dofs.label(1) == "q4");
  CHECK(dofs.label(2) == "tip.y");
  CHECK(dofs[2].partition == Partition::blade);
  CHECK(dofs[2].blade == 2);
  CHECK(*dofs.find("tip.y") == 2);
}

TEST_CASE("bad DOF CSV files name the file and the line") {
  check_error("h.csv", "row,node,component,partition\n1,a,x,rotor\n", 1, "expected 'index,node");
  check_error("e.csv", "", 1, "empty");
  check_error("f.csv", kHeader + "1,a,x\n", 2, "expected 4");
  check_error("i.csv", kHeader + "0,a,x,rotor\n", 2, "1-based matrix row");
  check_error("r.csv", kHeader + "1,a,x,rotor\n3,a,y,rotor\n", 3, "index must be 1..2");
  check_error("d.csv", kHeader + "1,a,x,rotor\n1,a,y,rotor\n", 3, "index 1 appears twice");
  check_error("l.csv", kHeader + "1,a,x,rotor\n2,a,x,rotor\n", 3, "DOF 'a.x' appears twice");
  check_error("c.csv", kHeader + "1,a,w,rotor\n", 2, "component 'w'");
  check_error("p.csv", kHeader + "1,a,x,shaft\n", 2, "partition 'shaft'");
  check_error("g.csv", kHeader + "1,disk,,rotor\n", 2, "q<number>");
  check_error("n.csv", kHeader + "1,,x,rotor\n", 2, "node is empty");
  check_error("o.csv", kHeader, 1, "no DOF rows");
  check_error("t.csv", kHeader + "1,a,x,rotor\n2,a,y,", 3, "looks truncated");
}
