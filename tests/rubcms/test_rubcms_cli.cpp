// rubcms's command line without CalculiX: CalculiX matrices already written
// (tests/model/data/ccx_brick) and Matrix Market input; the v1 model contract of
// what it writes; bad input with exit 2.
#include <Eigen/Dense>
#include <cmath>

#include "rub/model/model_files.hpp"
#include "rubcms_test_support.hpp"

namespace fs = std::filesystem;
using rub::test::contains;
using rub::test::run;

namespace {

const std::string kRubcms = RUB_RUBCMS;
const fs::path kBrick = fs::path(RUB_MODEL_TEST_DATA) / "ccx_brick";

std::vector<std::string> brick_args(const fs::path& out) {
  return {(kBrick / "brick.sti").string(), "--deck", (kBrick / "brick.inp").string(), "--boundary", "tip",
          "--modes", "6", "--units", "mm", "-o", out.string(), "--compare", "8", "--quiet"};
}

}  // namespace

TEST_CASE("rubcms --help and --version") {
  const auto help = run(kRubcms, {"--help"});
  CHECK(help.code == 0);
  CHECK(contains(help.out, "usage: rubcms INPUT --boundary NODES --modes M -o OUTDIR"));
  CHECK(contains(help.out, "--speed"));
  CHECK(run(kRubcms, {"--version"}).code == 0);
}

TEST_CASE("CalculiX matrices in, the v1 model out: loadable, frequencies above the full ones, exact flexibility") {
  const fs::path out = rub::test::scratch() / "brick";
  const auto r = run(kRubcms, brick_args(out));
  REQUIRE(r.code == 0);
  CHECK(r.out.empty());  // --quiet
  for (const char* f : {"M.mtx", "K.mtx", "dofs.csv", "report.json"}) CHECK(fs::exists(out / f));
  rub::ModelFiles files;
  files.mass = out / "M.mtx";
  files.stiffness = out / "K.mtx";
  files.dofs = out / "dofs.csv";
  const rub::LinearModel model = rub::read_model(files);
  REQUIRE(model.size() == 12 + 6);
  // The tip set's four nodes keep their ids, x y z each; then q1..q6.
  CHECK(model.dofs().label(0) == "17.x");
  CHECK(model.dofs().label(11) == "20.z");
  CHECK(model.dofs().label(12) == "q1");
  const std::string report = rub::test::slurp(out / "report.json");
  const auto full = rub::test::json_numbers(report, "full_hz");
  const auto reduced = rub::test::json_numbers(report, "reduced_hz");
  REQUIRE(full.size() == 8);
  REQUIRE(reduced.size() == 8);
  CHECK(std::abs(full[0] - 6277.571) < 6e-7 * 6277.571);  // ccx's printed first frequency (brick.dat)
  for (size_t j = 0; j < 8; ++j) {
    CHECK(reduced[j] >= full[j] * (1 - 1e-10));
    if (j) CHECK(full[j] >= full[j - 1]);
  }
  // The written model's own frequencies are report.json's reduced ones (SI units: unchanged by the mm -> m scaling).
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> s(Eigen::MatrixXd(model.stiffness()),
                                                              Eigen::MatrixXd(model.mass()));
  CHECK(std::abs(std::sqrt(s.eigenvalues()(0)) / (2 * M_PI) - reduced[0]) < 1e-9 * reduced[0]);
  CHECK(rub::test::json_number(report, "max_relative_error") < 1.0);
  CHECK(rub::test::json_number(report, "max_relative_error") > 0.0);
  CHECK(std::abs(rub::test::json_number(report, "radius") - 0.0) < 1e-15);  // node 17 sits on the axis
  // Static flexibility of the tip nodes reduced = full.
  const size_t at = report.find("\"static_flexibility\"");
  REQUIRE(at != std::string::npos);
  CHECK(rub::test::json_number(report.substr(at), "max_relative_error") < 1e-9);
  // SI: the mass of the model in kg (a 10 x 10 x 40 mm steel column: 3.12e-2 kg in all, the free part less).
  CHECK(model.mass().coeff(12, 12) == doctest::Approx(1.0).epsilon(1e-9));  // q mass-normalised
}

TEST_CASE("node names, partitions, a one-node set names its node, and Matrix Market input") {
  const fs::path out = rub::test::scratch() / "named";
  auto args = brick_args(out);
  args[4] = "Corner,18@blade2";  // a one-node set and a node id
  args.insert(args.end(), {"--modes-partition", "blade2", "--shapes"});
  const auto r = run(kRubcms, args);
  REQUIRE(r.code == 0);
  const std::string csv = rub::test::slurp(out / "dofs.csv");
  CHECK(contains(csv, "1,Corner,x,blade2\n"));
  CHECK(contains(csv, "4,18,x,blade2\n"));
  CHECK(contains(csv, "7,q1,,blade2\n"));
  CHECK(contains(rub::test::slurp(out / "shapes.csv"), "model,mode,frequency_hz,Corner.x,Corner.y"));

  // The reduced model, given back as Matrix Market with its DOF map, reduces again (Guyan onto one node).
  const fs::path again = rub::test::scratch() / "again";
  const auto g = run(kRubcms, {(out / "M.mtx").string(), "--stiffness", (out / "K.mtx").string(), "--dofs",
                               (out / "dofs.csv").string(), "--boundary", "Corner", "--modes", "0", "-o",
                               again.string(), "--compare", "3", "--quiet"});
  REQUIRE(g.code == 0);
  CHECK(contains(rub::test::slurp(again / "dofs.csv"), "1,Corner,x,blade2\n"));
}

TEST_CASE("bad input: exit 2 and a message that names the problem") {
  const fs::path out = rub::test::scratch() / "bad";
  auto with = [&](int index, const std::string& value) {
    auto a = brick_args(out);
    a[static_cast<size_t>(index)] = value;
    return run(kRubcms, a);
  };
  auto r = with(4, "99999");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "'99999' is not a node of the model"));
  r = with(4, "no_such_set");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "nor a node set of"));
  CHECK(contains(r.err, "ROOT"));  // the sets it has
  r = with(4, "1");  // a clamped node: in no DOF
  CHECK(r.code == 2);
  CHECK(contains(r.err, "'1' is not a node of the model"));
  r = with(4, "tip,17");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "node 17 is given twice"));
  r = with(4, "tip@casing7");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "partition 'casing7'"));
  r = with(6, "500");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "modes = 500"));
  r = with(8, "furlongs");
  CHECK(r.code == 2);
  CHECK(contains(r.err, "--units furlongs"));
  r = run(kRubcms, {(kBrick / "nothing.sti").string(), "--boundary", "1", "--modes", "1", "-o", out.string()});
  CHECK(r.code == 2);
  CHECK(contains(r.err, "nothing.sti: file not found"));
  r = run(kRubcms, {(kBrick / "brick.sti").string(), "--boundary", "17", "-o", out.string()});
  CHECK(r.code == 2);
  CHECK(contains(r.err, "--modes M is required"));
  r = run(kRubcms, {(kBrick / "brick.sti").string(), "--modes", "2", "-o", out.string()});
  CHECK(r.code == 2);
  CHECK(contains(r.err, "--boundary"));
  r = run(kRubcms, {"--bogus"});
  CHECK(r.code == 2);
  // --speed needs a deck that rubcms runs itself.
  auto s = brick_args(out);
  s.insert(s.end(), {"--speed", "100"});
  r = run(kRubcms, s);
  CHECK(r.code == 2);
  CHECK(contains(r.err, "--speed and --check-speed need a CalculiX deck"));
  // A deck input when ccx cannot be run.
  r = run(kRubcms, {(kBrick / "brick.inp").string(), "--boundary", "tip", "--modes", "2", "-o", out.string(),
                    "--ccx", "/nonexistent/ccx"});
  CHECK(r.code == 2);
  CHECK(contains(r.err, "could not be run: is CalculiX installed"));
}

TEST_CASE("a non-symmetric stiffness is refused (exit 2)") {
  const fs::path d = rub::test::scratch() / "nonsym";
  fs::create_directories(d);
  std::ofstream(d / "M.mtx") << "%%MatrixMarket matrix coordinate real general\n3 3 3\n1 1 1\n2 2 1\n3 3 1\n";
  std::ofstream(d / "K.mtx") << "%%MatrixMarket matrix coordinate real general\n3 3 5\n1 1 2\n2 2 2\n3 3 2\n1 2 -1\n2 1 -0.5\n";
  std::ofstream(d / "dofs.csv") << "index,node,component,partition\n1,a,x,other\n2,b,x,other\n3,c,x,other\n";
  const auto r = run(kRubcms, {(d / "M.mtx").string(), "--stiffness", (d / "K.mtx").string(), "--dofs",
                               (d / "dofs.csv").string(), "--boundary", "a", "--modes", "0", "-o", (d / "out").string()});
  CHECK(r.code == 2);
  CHECK(contains(r.err, "not symmetric"));
}

TEST_CASE("--plot draws full vs reduced frequencies (scripts/models/plot_cms.py)") {
  const fs::path out = rub::test::scratch() / "brick_plot";
  std::vector<std::string> args = brick_args(out);
  args.push_back("--plot");
  const auto r = run(kRubcms, args);
  REQUIRE(r.code == 0);
  CHECK(!contains(r.err, "plot failed"));
  REQUIRE(fs::exists(out / "plots" / "frequencies.png"));
  CHECK(fs::file_size(out / "plots" / "frequencies.png") > 10000);
}
