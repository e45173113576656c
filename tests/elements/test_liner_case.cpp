// The blade_law and liner case tables: the law they build (penalty, Fig 3 blade,
// liner tracks at R_p + clearance, stagger from the points, defaults), errors
// naming the key, file and line, and the wear.csv reader with its mismatch errors.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <unistd.h>

#include "input_error_of.hpp"
#include "map_params.hpp"
#include "rub/elements/contact_kernel.hpp"
#include "rub/elements/liner_case.hpp"
#include "scratch.hpp"

using namespace rub;
using rub::testing::input_error_of;
using rub::testing::MapParams;

namespace {

// A stage-like element table declaring the two nested tables.
const TableDeclaration& stage_declaration() {
  static const TableDeclaration d{
      .name = "stage",
      .keys = {{.name = "blade_law", .kind = KeyKind::table, .fallback = decl::absent("none"),
                .items = &blade_law_declaration()},
               {.name = "liner", .kind = KeyKind::table, .fallback = decl::absent("none"),
                .items = &liner_declaration()},
               {.name = "stiffness", .kind = KeyKind::number, .fallback = decl::absent("none")}}};
  return d;
}

StageGeometry geometry() {
  StageGeometry g;
  g.blades = 12;
  g.names = {"LE", "MC", "TE"};
  g.radius = {0.3, 0.3, 0.3};
  g.angle = {0.0, -0.05, -0.1};
  g.axial = {0.0, 0.015, 0.03};
  g.clearance = 5e-6;
  g.stiffness = 2e7;
  g.friction = 0.1;
  g.element = 3;
  return g;
}

std::filesystem::path scratch(const std::string& name, const std::string& text) {
  const auto p = rub::test::process_dir("rub_test_liner_case_") / name;
  std::ofstream(p) << text;
  return p;
}

MapParams liner_table() {
  MapParams l;
  l.set("cells", 360L).set("depth", 2e-3).set("width", 0.01).set("density", 1500.0);
  l.set("friction_wear", 0.15).set("cut_law", std::vector<double>{50.0, 0.0, 450.0, 40e-6});
  return l;
}

std::shared_ptr<const TipNormalLaw> build(const MapParams& element, StageGeometry g = geometry()) {
  return read_tip_law(DeclaredParams(element, stage_declaration()), g);
}

// A wear.csv of element 3 with two snapshots, for `tracks` of `cells` cells.
std::string wear_csv(int cells, const std::vector<std::string>& tracks) {
  std::ostringstream s;
  s.precision(17);
  s << "t,element,track,cell,angle,wear\n";
  for (double t : {0.5, 1.0})
    for (const auto& name : tracks)
      for (int j = 0; j < cells; ++j)
        s << t << ",3," << name << "," << j << "," << (j + 0.5) * 2 * std::numbers::pi / cells << ","
          << t * 1e-6 * (1 + std::cos(6 * (j + 0.5) * 2 * std::numbers::pi / cells)) << "\n";
  return s.str();
}

}  // namespace

TEST_CASE("neither table: the penalty law; a blade_law alone: the blade against the bare casing") {
  MapParams e("[element 3]");
  const auto penalty = std::dynamic_pointer_cast<const PenaltyLaw>(build(e));
  REQUIRE(penalty);
  CHECK(penalty->stiffness() == 2e7);
  MapParams b;
  b.set("loading", std::vector<double>{0, 0, 1e-4, 1000, 2e-4, 1800}).set("unloading", std::vector<double>{0, 0, 1e-4, 2000});
  e.set("blade_law", b);
  const auto law = std::dynamic_pointer_cast<const LinerLaw>(build(e));
  REQUIRE(law);
  CHECK_FALSE(law->has_liner());
  CHECK(law->blade().has_history());
}

TEST_CASE("a liner: one track per point at R_p + clearance, defaults, the stagger of the LE/TE points") {
  MapParams e("[element 3]");
  e.set("liner", liner_table());
  const auto law = std::dynamic_pointer_cast<const LinerLaw>(build(e));
  REQUIRE(law);
  REQUIRE(law->wear_tracks() == 3);
  const LinerTrackParams& t = law->wear_track(2).params();
  CHECK(t.name == "TE");
  CHECK(t.cells == 360);
  CHECK(t.radius == doctest::Approx(0.300005));
  CHECK(t.friction_casing == 0.15);  // = friction_wear by default
  CHECK(t.smoothing_linear == 1.0);
  CHECK(t.cut.threshold() == 50.0);
  CHECK(t.cut.depth(450.0) == doctest::Approx(40e-6));
  CHECK_FALSE(t.frozen);
  // The blade is the element's contact spring: P = k E+ against a hard region (threshold).
  CHECK_FALSE(law->blade().has_history());
}

TEST_CASE("liner errors name the key: cells per blade, two cut laws, widths, a bad cut-law file row") {
  MapParams e("[element 3]");
  MapParams l = liner_table();
  l.set("cells", 20L);
  e.set("liner", l);
  CHECK(input_error_of([&] { build(e); }).find("[element 3] liner cells = 20: must be >= 2 per blade (24)") !=
        std::string::npos);
  l = liner_table();
  l.set("cut_stiffness", 1e7);
  e.set("liner", l);
  CHECK(input_error_of([&] { build(e); }).find("cut_stiffness") != std::string::npos);
  l = liner_table();
  l.set("width", std::vector<double>{0.01, 0.02});
  e.set("liner", l);
  CHECK(input_error_of([&] { build(e); }).find("width") != std::string::npos);
  const auto bad = scratch("cut.csv", "load_N, cut_m\n50, 0\n450, 4e-5\n400, 5e-5\n");
  l = liner_table();
  l.erase("cut_law").set("cut_law_file", bad.string());
  e.set("liner", l);
  const std::string m = input_error_of([&] { build(e); });
  CHECK(m.find(bad.string() + ":4:") != std::string::npos);
  CHECK(m.find("liner.cut_law") != std::string::npos);
  std::filesystem::remove(bad);
  l = liner_table();
  l.set("depth", -1e-3);
  e.set("liner", l);
  CHECK(input_error_of([&] { build(e); }).find("depth") != std::string::npos);
}

TEST_CASE("wear_file: the last snapshot by default, a given time, a frozen liner starts from it") {
  const auto file = scratch("wear.csv", wear_csv(360, {"LE", "MC", "TE"}));
  MapParams e("[element 3]");
  MapParams l = liner_table();
  l.set("wear_file", file.string()).set("frozen", true);
  e.set("liner", l);
  const auto law = std::dynamic_pointer_cast<const LinerLaw>(build(e));
  REQUIRE(law);
  const auto h = law->initial_history(12, 3);
  std::vector<double> map(360);
  law->wear_map(*h, 1, map);
  CHECK(map[0] == doctest::Approx(1e-6 * (1 + std::cos(6 * 0.5 * 2 * std::numbers::pi / 360))));
  CHECK(law->wear_track(1).params().frozen);
  WearFileSpec spec{file, "k", 3, 0.5, {"LE", "MC", "TE"}, 360, 2e-3};
  CHECK(read_wear_file(spec)[2][0] == doctest::Approx(0.5 * map[0]));
  std::filesystem::remove(file);
}

TEST_CASE("a wear file that does not match the liner is an error naming the file and line") {
  const auto file = scratch("wear_mismatch.csv", wear_csv(180, {"LE", "MC", "TE"}));
  WearFileSpec spec{file, "[element 3].liner.wear_file", 3, std::nullopt, {"LE", "MC", "TE"}, 360, 2e-3};
  // 180 cells given to a liner of 360: the first row's angle is not cell 0's centre.
  std::string m = input_error_of([&] { read_wear_file(spec); });
  CHECK(m.find(file.string() + ":2:") != std::string::npos);
  CHECK(m.find("[element 3].liner.wear_file") != std::string::npos);
  std::ofstream(file) << wear_csv(360, {"LE", "XX", "TE"});
  m = input_error_of([&] { read_wear_file(spec); });
  CHECK(m.find("track 'XX'") != std::string::npos);
  spec.cells = 360;
  spec.tracks = {"LE", "MC", "TE", "ZZ"};
  std::ofstream(file) << wear_csv(360, {"LE", "MC", "TE"});
  CHECK(input_error_of([&] { read_wear_file(spec); }).find("no wear for element 3 track ZZ") !=
        std::string::npos);
  spec.tracks = {"LE", "MC", "TE"};
  spec.depth = 1e-7;
  CHECK(input_error_of([&] { read_wear_file(spec); }).find("outside [0, depth]") != std::string::npos);
  std::ofstream(file) << "time,element\n";
  CHECK(input_error_of([&] { read_wear_file(spec); }).find(":1:") != std::string::npos);
  std::filesystem::remove(file);
}

TEST_CASE("wear file (fuzz_wear): a non-integral or huge element number is another element; later snapshots replace earlier ones") {
  // An element field of 1e300 or nan was cast to int (undefined behaviour).
  const auto file = scratch("wear_fuzz.csv", "t,element,track,cell,angle,wear\n"
                                             "0.5,1e300,LE,0,0.1,0\n0.5,nan,LE,0,0.1,0\n0.5,3.5,LE,0,0.1,0\n");
  WearFileSpec spec{file, "k", 3, std::nullopt, {"LE"}, 1, 2e-3};
  CHECK(input_error_of([&] { read_wear_file(spec); }).find("no wear for element 3 track LE cell 0") !=
        std::string::npos);
  // Snapshots in any order: the latest wins; a cell twice in it names both lines.
  const double c = std::numbers::pi;  // the centre of cell 0 of 1
  std::ofstream(file) << "t,element,track,cell,angle,wear\n2,3,LE,0," << c << ",2e-4\n1,3,LE,0," << c
                      << ",1e-4\n3,3,LE,0," << c << ",3e-4\n";
  CHECK(read_wear_file(spec)[0][0] == doctest::Approx(3e-4));
  std::ofstream(file) << "t,element,track,cell,angle,wear\n1,3,LE,0," << c << ",1e-4\n1,3,LE,0," << c << ",2e-4\n";
  CHECK(input_error_of([&] { read_wear_file(spec); }).find(":3: k: cell 0 twice (also on line 2)") !=
        std::string::npos);
  std::filesystem::remove(file);
  // Not a regular file: the input-file check, not an endless read.
  spec.file = "/dev/zero";
  CHECK(input_error_of([&] { read_wear_file(spec); }).find("/dev/zero") != std::string::npos);
}
