// DeclaredParams: reads through a declaration take the kind, default and range
// from it, record defaults for the resolved case, and name the key in errors.
#include "rub/elements/element_declaration.hpp"

#include <doctest/doctest.h>

#include <map>

#include "element_test_support.hpp"
#include "map_params.hpp"

using namespace rub;
using rub::testing::MapParams;

namespace {

// MapParams that also records the defaults taken (as the case loader does).
class Recording final : public Params {
 public:
  explicit Recording(const MapParams& p) : p_(p) {}
  bool has(std::string_view k) const override { return p_.has(k); }
  double number(std::string_view k) const override { return p_.number(k); }
  long integer(std::string_view k) const override { return p_.integer(k); }
  bool boolean(std::string_view k) const override { return p_.boolean(k); }
  std::string string(std::string_view k) const override { return p_.string(k); }
  std::vector<double> numbers(std::string_view k) const override { return p_.numbers(k); }
  std::vector<std::string> strings(std::string_view k) const override { return p_.strings(k); }
  std::unique_ptr<Params> table(std::string_view k) const override { return p_.table(k); }
  std::vector<std::unique_ptr<Params>> tables(std::string_view k) const override {
    return p_.tables(k);
  }
  InputError error(std::string_view k, std::string_view what) const override {
    return p_.error(k, what);
  }
  std::filesystem::path path(std::string_view k) const override { return p_.path(k); }
  std::string where() const override { return p_.where(); }
  void used_default(std::string_view k, const Value& v) const override {
    defaults[std::string(k)] = v;
  }
  mutable std::map<std::string, Value> defaults;

 private:
  const MapParams& p_;
};

const TableDeclaration& point_declaration() {
  static const TableDeclaration d{
      .name = "point",
      .summary = "a contact point",
      .keys = {{.name = "name", .kind = KeyKind::string, .meaning = "label"},
               {.name = "radius",
                .kind = KeyKind::number,
                .unit = "m",
                .range = decl::positive(),
                .meaning = "tip radius"}}};
  return d;
}

const TableDeclaration& widget_declaration() {
  static const TableDeclaration d{
      .name = "widget",
      .summary = "every kind once",
      .keys = {{.name = "k", .kind = KeyKind::number, .unit = "N/m", .range = decl::positive(),
                .meaning = "stiffness"},
               {.name = "mu", .kind = KeyKind::number, .fallback = decl::value(0.25),
                .range = decl::non_negative(), .meaning = "friction"},
               {.name = "n", .kind = KeyKind::integer, .fallback = decl::value(3L),
                .range = decl::at_least(1), .meaning = "count"},
               {.name = "on", .kind = KeyKind::boolean, .fallback = decl::value(true),
                .meaning = "switch"},
               {.name = "mode", .kind = KeyKind::string, .fallback = decl::value("fast"),
                .choices = {"fast", "slow", "exact"}, .meaning = "mode"},
               {.name = "width", .kind = KeyKind::number,
                .range = decl::between(0.0, 1.0, true, false, "in (0, 1]"), .meaning = "w"},
               {.name = "ratios", .kind = KeyKind::number_or_numbers,
                .range = decl::non_negative(), .meaning = "ratios"},
               {.name = "where_to", .kind = KeyKind::node, .fallback = decl::value("ground"),
                .meaning = "node"},
               {.name = "ring", .kind = KeyKind::nodes, .meaning = "nodes"},
               {.name = "points", .kind = KeyKind::tables, .meaning = "points",
                .items = &point_declaration()}}};
  return d;
}

}  // namespace

TEST_CASE("declared defaults are returned and recorded; given values are checked") {
  MapParams m("[element 4]");
  m.set("k", 2.0);
  Recording r(m);
  const DeclaredParams p(r, widget_declaration());
  CHECK(p.number("k") == 2.0);
  CHECK(p.number("mu") == 0.25);
  CHECK(p.integer("n") == 3);
  CHECK(p.boolean("on"));
  CHECK(p.string("mode") == "fast");
  CHECK(p.node("where_to") == "ground");
  CHECK(std::get<double>(r.defaults.at("mu")) == 0.25);
  CHECK(std::get<long>(r.defaults.at("n")) == 3);
  CHECK(std::get<bool>(r.defaults.at("on")));
  CHECK(std::get<std::string>(r.defaults.at("mode")) == "fast");
  CHECK(std::get<std::string>(r.defaults.at("where_to")) == "ground");
  CHECK(r.defaults.count("k") == 0);
  // A required key that is absent: the Params' own message.
  CHECK_THROWS_WITH_AS(p.number("width"), doctest::Contains("[element 4] width"), InputError);
}

TEST_CASE("ranges, choices and kinds name the key and the constraint") {
  auto error_of = [](MapParams m, auto read) {
    Recording r(m);
    const DeclaredParams p(r, widget_declaration());
    try {
      read(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  MapParams m("[element 2]");
  CHECK(error_of(MapParams(m).set("k", 0.0), [](auto& p) { p.number("k"); }) ==
        "[element 2] k = 0: must be > 0");
  CHECK(error_of(MapParams(m).set("k", std::numeric_limits<double>::infinity()),
                 [](auto& p) { p.number("k"); }) == "[element 2] k = inf: must be > 0");
  CHECK(error_of(MapParams(m).set("mu", -0.5), [](auto& p) { p.number("mu"); }) ==
        "[element 2] mu = -0.5: must be >= 0");
  CHECK(error_of(MapParams(m).set("n", 0), [](auto& p) { p.integer("n"); }) ==
        "[element 2] n = 0: must be >= 1");
  CHECK(error_of(MapParams(m).set("width", 0.0), [](auto& p) { p.number("width"); }) ==
        "[element 2] width = 0: must be in (0, 1]");
  CHECK(error_of(MapParams(m).set("width", 1.0), [](auto& p) { p.number("width"); }) == "no error");
  CHECK(error_of(MapParams(m).set("mode", "quick"), [](auto& p) { p.string("mode"); }) ==
        "[element 2] mode = \"quick\": must be fast, slow or exact");
  CHECK(error_of(MapParams(m).set("ratios", std::vector<double>{0.1, -0.2}),
                 [](auto& p) { p.numbers("ratios"); })
            .find("must be >= 0") != std::string::npos);
  CHECK(error_of(MapParams(m).set("ratios", "x"), [](auto& p) { p.numbers("ratios"); })
            .find("must be a number or a list of numbers") != std::string::npos);
  CHECK(error_of(MapParams(m).set("where_to", 1.5), [](auto& p) { p.node("where_to"); })
            .find("must be a node id") != std::string::npos);
}

TEST_CASE("number_or_numbers, node ids and nested tables") {
  MapParams m("[element 1]");
  m.set("ratios", 0.02).set("where_to", 1042).set("ring", std::vector<double>{7, 8, 9});
  m.add("points", MapParams().set("name", "LE").set("radius", 0.3));
  m.add("points", MapParams().set("name", "TE").set("radius", -0.3));
  Recording r(m);
  const DeclaredParams p(r, widget_declaration());
  CHECK(p.numbers("ratios") == std::vector<double>{0.02});
  CHECK(p.node("where_to") == "1042");
  CHECK(p.nodes("ring") == std::vector<std::string>{"7", "8", "9"});
  const auto points = p.tables("points");
  REQUIRE(points.size() == 2);
  CHECK(&points[0].declaration() == &point_declaration());
  CHECK(points[0].string("name") == "LE");
  CHECK(points[0].number("radius") == 0.3);
  CHECK_THROWS_WITH_AS(points[1].number("radius"),
                       doctest::Contains("[element 1] points[2] radius = -0.3: must be > 0"),
                       InputError);
}

TEST_CASE("model rows: node components and DOF labels, errors naming the key") {
  const LinearModel model =
      rub::testing::model_of({"disk.x", "disk.y", "c1.x"}, Eigen::MatrixXd::Identity(3, 3),
                             Eigen::MatrixXd::Identity(3, 3));
  MapParams m("[element 3]");
  m.set("where_to", "c1");
  Recording r(m);
  const DeclaredParams p(r, widget_declaration(), &model);
  CHECK(p.node_row("where_to", "disk", "y") == 1);
  CHECK(p.label_row("where_to", "c1.x") == 2);
  CHECK_THROWS_WITH_AS(p.node_row("where_to", "c1", "y"),
                       doctest::Contains("node 'c1' has no y DOF in the model"), InputError);
  CHECK_THROWS_WITH_AS(p.node_row("where_to", "c9", "x"),
                       doctest::Contains("[element 3] where_to = \"c1\": node 'c9' is not in the model"),
                       InputError);
  CHECK_THROWS_WITH_AS(p.label_row("where_to", "disk.z"),
                       doctest::Contains("DOF 'disk.z' is not in the model"), InputError);
}

TEST_CASE("Range::contains: open and closed ends, never a non-finite value") {
  const Range r = decl::between(0.0, 2.0, true, false, "in (0, 2]");
  CHECK(!r.contains(0.0));
  CHECK(r.contains(1e-300));
  CHECK(r.contains(2.0));
  CHECK(!r.contains(2.0000001));
  CHECK(!r.contains(std::nan("")));
  CHECK(decl::finite().contains(-1e300));
  CHECK(!decl::finite().contains(-std::numeric_limits<double>::infinity()));
  CHECK(decl::at_least(1).describe() == ">= 1");
  CHECK(decl::finite().describe() == "finite");
}
