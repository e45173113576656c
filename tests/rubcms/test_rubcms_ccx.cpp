// rubcms driving CalculiX (label `models`: needs Debian's calculix-ccx): a deck
// run through ccx gives the matrices ccx writes itself, a ccx failure is bad
// input with ccx's message, and a two-speed model's square law holds at a
// middle speed against a ccx run there.
#include <cmath>

#include "rubcms_test_support.hpp"

namespace fs = std::filesystem;
using rub::test::contains;
using rub::test::run;

namespace {

const std::string kRubcms = RUB_RUBCMS;
const fs::path kBrick = fs::path(RUB_MODEL_TEST_DATA) / "ccx_brick";

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

// A Matrix Market file without its comment lines (they name the source).
std::string body(const fs::path& p) {
  std::istringstream in(rub::test::slurp(p));
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.empty() || line[0] != '%') out += line + "\n";
  return out;
}

}  // namespace

TEST_CASE("a deck run through ccx reduces exactly as the matrices ccx wrote for it") {
  const fs::path a = rub::test::scratch() / "deck", b = rub::test::scratch() / "sti";
  const std::vector<std::string> common = {"--boundary", "tip", "--modes", "6", "--units", "mm", "--compare", "8", "--quiet"};
  auto args = common;
  args.insert(args.begin(), (kBrick / "brick.inp").string());
  args.insert(args.end(), {"-o", a.string()});
  const auto r = run(kRubcms, args);
  REQUIRE(r.code == 0);
  CHECK_FALSE(fs::exists(a / "ccx"));  // the job folder is removed (--keep-job keeps it)
  args = common;
  args.insert(args.begin(), {(kBrick / "brick.sti").string(), "--deck", (kBrick / "brick.inp").string()});
  args.insert(args.end(), {"-o", b.string()});
  REQUIRE(run(kRubcms, args).code == 0);
  const auto ra = rub::test::slurp(a / "report.json"), rb = rub::test::slurp(b / "report.json");
  const auto fa = rub::test::json_numbers(ra, "reduced_hz"), fb = rub::test::json_numbers(rb, "reduced_hz");
  REQUIRE(fa.size() == 8);
  for (size_t j = 0; j < 8; ++j) CHECK(relative(fa[j], fb[j]) < 1e-12);
  CHECK(body(a / "K.mtx") == body(b / "K.mtx"));
  CHECK(body(a / "M.mtx") == body(b / "M.mtx"));
}

TEST_CASE("a deck ccx rejects: exit 2 with ccx's *ERROR lines") {
  const fs::path d = rub::test::scratch() / "broken";
  fs::create_directories(d);
  std::string deck = rub::test::slurp(kBrick / "brick.inp");
  const size_t at = deck.find("MATERIAL=STEEL\n*STEP");
  REQUIRE(at != std::string::npos);
  deck.replace(at, 14, "MATERIAL=GOLD");
  std::ofstream(d / "broken.inp") << deck;
  const auto r = run(kRubcms, {(d / "broken.inp").string(), "--boundary", "tip", "--modes", "2", "-o", (d / "out").string()});
  CHECK(r.code == 2);
  CHECK(contains(r.err, "ccx failed on"));
  CHECK(contains(r.err, "*ERROR"));
  CHECK(contains(r.err, "the whole log:"));
}

TEST_CASE("two speeds: K1 at the top speed, and the square law against ccx at a middle speed") {
  // The brick column stands along z: spun about the x axis through its root it is a radial blade.
  const fs::path out = rub::test::scratch() / "speeds";
  const auto r = run(kRubcms, {(kBrick / "brick.inp").string(), "--boundary", "tip", "--modes", "8", "--units", "mm",
                               "-o", out.string(), "--compare", "6", "--speed", "6000", "--check-speed", "4000",
                               "--axis", "0,5,0,1,0,0", "--quiet"});
  REQUIRE(r.code == 0);
  REQUIRE(fs::exists(out / "K1.mtx"));
  const std::string report = rub::test::slurp(out / "report.json");
  const auto rest = rub::test::json_numbers(report, "full_hz");
  const auto ccx1 = rub::test::json_numbers(report, "ccx_full_hz_1");
  const auto red1 = rub::test::json_numbers(report, "reduced_hz_1");
  REQUIRE(ccx1.size() == 6);
  REQUIRE(red1.size() == 6);
  CHECK(ccx1[0] > rest[0] * 1.01);  // centrifugal stiffening of the first bending mode
  // K1 keeps what the prestress adds about the undeformed mesh; the stretch of this stubby
  // column (strain 3e-3) is left out: 1.2e-3 here.
  CHECK(relative(red1[0], ccx1[0]) < 3e-3);
  const size_t at = report.find("\"check\"");
  REQUIRE(at != std::string::npos);
  const std::string check = report.substr(at);
  const auto ccx_mid = rub::test::json_numbers(check, "ccx_full_hz");
  const auto law_mid = rub::test::json_numbers(check, "square_law_reduced_hz");
  REQUIRE(ccx_mid.size() == 6);
  CHECK(ccx_mid[0] > rest[0]);
  CHECK(ccx_mid[0] < ccx1[0]);
  CHECK(relative(law_mid[0], ccx_mid[0]) < 2e-3);
  CHECK(rub::test::json_number(check, "max_relative_error") < 1e-2);
}
