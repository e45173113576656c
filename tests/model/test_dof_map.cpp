#include "rub/model/dof_map.hpp"

#include <doctest/doctest.h>

#include "rub/model/error.hpp"

using namespace rub;

TEST_CASE("labels parse into node and component") {
  auto d = parse_dof_label("disk.rx");
  REQUIRE(d);
  CHECK(d->node == "disk");
  CHECK(d->component == "rx");
  CHECK(parse_dof_label("q12")->node == "q12");
  CHECK_FALSE(parse_dof_label("disk.w"));
  CHECK_FALSE(parse_dof_label(".x"));
  CHECK_FALSE(parse_dof_label("qx"));
}

TEST_CASE("a DofMap finds rows by label and rejects duplicates") {
  DofMap map({{"disk", "x"}, {"disk", "y"}, {"q1", ""}});
  CHECK(map.size() == 3);
  CHECK(*map.find("disk.y") == 1);
  CHECK(*map.find("disk", "x") == 0);
  CHECK(*map.find("q1") == 2);
  CHECK_FALSE(map.find("disk.z"));
  CHECK_THROWS_AS(DofMap(std::vector<DofInfo>{{"a", "x"}, {"a", "x"}}), InputError);
}
