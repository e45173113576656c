// The registry: make_element finds every type's declaration and builder, every
// key read, errors naming the key.
#include "rub/elements/factory.hpp"

#include <doctest/doctest.h>

#include <algorithm>

#include "element_test_support.hpp"
#include "map_params.hpp"
#include "ring_model.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

LinearModel small_model() {
  RingSpec spec;
  spec.nodes = 4;
  return ring_model(spec);  // disk.x, disk.y, c1..c4 (x, y)
}

void expect_error(const MapParams& p, const LinearModel& m, const std::string& what) {
  CAPTURE(what);
  CHECK_THROWS_WITH_AS(make_element(p, m), doctest::Contains(what.c_str()), InputError);
}

}  // namespace

TEST_CASE("element_types lists every type make_element builds") {
  const auto types = element_types();
  for (const char* t : {"annular_snub", "centreline_snub", "cubic_spring", "dashpot", "gap_spring",
                        "gyroscopic", "harmonic_force", "table_force", "unbalance"})
    CHECK(std::find(types.begin(), types.end(), t) != types.end());
  CHECK(std::is_sorted(types.begin(), types.end()));
  CHECK(std::adjacent_find(types.begin(), types.end()) == types.end());
  REQUIRE(element_declarations().size() == types.size());
  for (const auto& t : types) {
    const ElementDeclaration* d = find_element_declaration(t);
    REQUIRE(d != nullptr);
    CHECK(d->type() == t);
    CHECK((d->build != nullptr));
  }
  CHECK(find_element_declaration("wobbler") == nullptr);
  const LinearModel m = small_model();
  MapParams p("[element 7]");
  p.set("type", "wobbler");
  expect_error(p, m, "[element 7] type = \"wobbler\": unknown element type (known: annular_snub");
}

TEST_CASE("textbook elements from tables: dof or dofs = [a, b], every key read") {
  const LinearModel m = small_model();
  MapParams cubic("[element 1]");
  cubic.set("type", "cubic_spring").set("dof", "disk.x").set("k3", 0.1);
  auto c = make_element(cubic, m);
  CHECK(c->dofs().size() == 1);
  CHECK(cubic.unasked().empty());
  MapParams gap("[element 2]");
  gap.set("type", "gap_spring").set("dofs", std::vector<std::string>{"disk.y", "c1.y"})
      .set("gap", 1.0).set("stiffness", 4.0);
  auto g = make_element(gap, m);
  REQUIRE(g->dofs().size() == 2);
  CHECK(g->dofs()[0] == 1);
  CHECK(g->dofs()[1] == 3);
  CHECK(gap.unasked().empty());
  MapParams dash("[element 3]");
  dash.set("type", "dashpot").set("dofs", std::vector<std::string>{"c2.x", "ground"})
      .set("c", 0.05);
  auto d = make_element(dash, m);
  CHECK(d->dofs().size() == 1);
  CHECK(d->traits().linear);
  CHECK(d->describe() == "element 3 (dashpot)");

  expect_error(MapParams(cubic).set("dof", "disk.z"), m,
               "[element 1] dof = \"disk.z\": DOF 'disk.z' is not in the model");
  expect_error(MapParams(cubic).set("dofs", std::vector<std::string>{"disk.x", "disk.y"}), m,
               "give either dof or dofs");
  expect_error(MapParams(gap).set("stiffness", 0.0), m,
               "[element 2] stiffness = 0: must be > 0");
  expect_error(MapParams(gap).set("dofs", std::vector<std::string>{"disk.y", "disk.y"}), m,
               "two different DOFs");
  expect_error(MapParams(dash).set("c", -1.0), m,
               "[element 3] c = -1: must be >= 0");
  expect_error(MapParams(dash).erase("c"), m,
               "[element 3] c: is required");
}

TEST_CASE("integer node ids are accepted where a node is named") {
  std::vector<DofInfo> dofs = {{"1042", "x"}, {"1042", "y"}};
  const LinearModel m(SparseMatrix(Eigen::MatrixXd::Identity(2, 2).sparseView()),
                      SparseMatrix(Eigen::MatrixXd::Identity(2, 2).sparseView()), DofMap(dofs));
  MapParams p("[element 1]");
  p.set("type", "unbalance").set("node", 1042).set("me", 1e-4);
  CHECK(make_element(p, m)->dofs().size() == 2);
}
