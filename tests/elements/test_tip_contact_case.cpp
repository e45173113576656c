// tip_contact from a case table: the declared keys, the model's nodes and
// components, the checks naming the key (the physics: test_tip_contact*.cpp).
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "element_test_support.hpp"
#include "map_params.hpp"
#include "rub/elements/factory.hpp"
#include "rub/elements/tip_contact.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

// disk (x, y, z, rx, ry), three blades with tip nodes bKa, bKb (x, y, z), a
// six-node ring c1..c6 (x, y), a casing node "case" (x, y) and a node "flat" (x only).
LinearModel stage_model() {
  std::vector<std::string> labels = {"disk.x", "disk.y", "disk.z", "disk.rx", "disk.ry"};
  // Appended piece by piece (GCC 12 warns falsely on chained operator+).
  auto label = [](char kind, int i, const char* node, const char* c) {
    std::string s(1, kind);
    s += std::to_string(i);
    s += node;
    s += '.';
    s += c;
    return s;
  };
  for (int k = 1; k <= 3; ++k)
    for (const char* n : {"a", "b"})
      for (const char* c : {"x", "y", "z"}) labels.push_back(label('b', k, n, c));
  for (int i = 1; i <= 6; ++i)
    for (const char* c : {"x", "y"}) labels.push_back(label('c', i, "", c));
  labels.insert(labels.end(), {"case.x", "case.y", "flat.x"});
  const Index n = static_cast<Index>(labels.size());
  return model_of(labels, Eigen::MatrixXd::Identity(n, n), Eigen::MatrixXd::Identity(n, n));
}

MapParams point(const std::string& name, double angle, double axial, std::vector<double> w) {
  MapParams p;
  p.set("name", name).set("angle", angle).set("axial", axial).set("radius", 0.3);
  if (!w.empty()) p.set("weights", w);
  return p;
}

MapParams stage_table() {
  MapParams p("[element 4]");
  p.set("type", "tip_contact").set("blades", 3).set("clearance", 1e-4).set("stiffness", 1e6)
      .set("friction", 0.1).set("rotor", "disk").set("lean", 0.1).set("hade", 0.05)
      .set("tip_nodes", std::vector<std::string>{"b1a", "b1b", "b2a", "b2b", "b3a", "b3b"})
      .set("ring_nodes", std::vector<std::string>{"c1", "c2", "c3", "c4", "c5", "c6"});
  p.add("points", point("LE", 0.05, -0.01, {0.8, 0.2}));
  p.add("points", point("TE", -0.05, 0.01, {0.2, 0.8}));
  p.set("profile", MapParams().set("kind", "ovality").set("lobes", 2).set("amplitude", 2e-5));
  return p;
}

}  // namespace

TEST_CASE("tip_contact from a table: DOF layout, every key read, names") {
  const LinearModel model = stage_model();
  MapParams p = stage_table();
  auto e = make_element(p, model);
  CHECK(p.unasked().empty());
  // rotor 5 + 3 blades x 2 nodes x 3 + 6 ring nodes x 2.
  REQUIRE(e->dofs().size() == 5 + 18 + 12);
  CHECK(e->dofs()[3] == *model.dofs().find("disk", "rx"));
  CHECK(e->dofs()[5] == *model.dofs().find("b1a", "x"));
  CHECK(e->dofs()[23] == *model.dofs().find("c1", "x"));
  const auto& stage = dynamic_cast<const TipContact&>(*e);
  CHECK(stage.contact_points() == 6);
  CHECK(stage.contact_point_name(3) == "blade2.TE");
  CHECK(e->probe_names()[4] == "blade1.TE.force");
  CHECK(e->traits().uses_velocity);
  CHECK(e->describe() == "element 4 (tip_contact)");
  // A casing centre node instead of the ring; a rotor without axial DOFs is fine.
  MapParams c = stage_table();
  c.erase("ring_nodes").set("casing_node", "case");
  CHECK(make_element(c, model)->dofs().size() == 5 + 18 + 2);
  // Virtual blades: no weights, one unnamed point.
  MapParams v("[element 4]");
  v.set("type", "tip_contact").set("blades", 12).set("clearance", 1e-4).set("stiffness", 1e6)
      .set("rotor", "disk").set("friction_sense", "rotation");
  v.add("points", MapParams().set("radius", 0.3));
  auto ev = make_element(v, model);
  CHECK(ev->dofs().size() == 5);
  CHECK(ev->probe_names()[0] == "blade1.force");
  CHECK_FALSE(ev->traits().uses_velocity);
}

TEST_CASE("tip_contact from a table: bad input names the element, the key and the constraint") {
  const LinearModel model = stage_model();
  auto expect = [&](MapParams q, const std::string& what) {
    CAPTURE(what);
    CHECK_THROWS_WITH_AS(make_element(q, model), doctest::Contains(what.c_str()), InputError);
  };
  expect(MapParams(stage_table()).set("lean", 1.5),
         "[element 4] lean = 1.5: must be within +-80 deg (+-1.396 rad)");
  expect(MapParams(stage_table()).set("hade", -1.4),
         "[element 4] hade = -1.4: must be within +-80 deg");
  expect(MapParams(stage_table()).set("blades", 0), "[element 4] blades = 0: must be >= 1");
  expect(MapParams(stage_table()).set("stiffness", 0.0), "stiffness = 0: must be > 0");
  expect(MapParams(stage_table()).set("friction_sense", "forward"), "friction_sense");
  expect(MapParams(stage_table()).set("tip_nodes", std::vector<std::string>{"b1a", "b1b", "b2a", "b2b"}),
         "[element 4] tip_nodes = [b1a, b1b, b2a, b2b]: give the same number of tip nodes for "
         "every blade (3 blades)");
  expect(MapParams(stage_table()).set("rotor", "flat"), "rotor = \"flat\": node 'flat' has no y DOF");
  expect(MapParams(stage_table()).set("rotor", "b1a"), "node 'b1a' appears twice");
  expect(MapParams(stage_table()).set("casing_node", "case"),
         "give either a casing centre node or ring_nodes");
  MapParams bad_radius = stage_table();
  bad_radius.erase("points");
  bad_radius.add("points", point("LE", 0.0, 0.0, {0.5, 0.5}).set("radius", -0.3));
  expect(bad_radius, "[element 4] points[1] radius = -0.3: must be > 0");
  MapParams bad_weights = stage_table();
  bad_weights.erase("points");
  bad_weights.add("points", point("LE", 0.0, 0.0, {1.0}));
  expect(bad_weights, "points[1] weights = [1]: needs one weight per tip node of a blade (2)");
  MapParams unnamed = stage_table();
  unnamed.erase("points");
  unnamed.add("points", point("LE", 0.0, 0.0, {0.5, 0.5}));
  unnamed.add("points", MapParams().set("radius", 0.3).set("weights", std::vector<double>{0.5, 0.5}));
  expect(unnamed, "points[2] name: every point needs a name when there are several");
  MapParams twice = stage_table();
  twice.add("points", point("LE", 0.0, 0.0, {0.5, 0.5}));
  expect(twice, "points[3] name = \"LE\": two points share the name");
  MapParams nothing = stage_table();
  nothing.erase("rotor").erase("tip_nodes");
  nothing.erase("points");
  nothing.add("points", MapParams().set("radius", 0.3));
  expect(nothing, "needs a rotor node or tip_nodes");
}
