// The committed reduced models of data/models/ (written by rubcms from CalculiX,
// scripts/models/): each loads through the case loader's read_model as a case's
// [model] table would, its frequencies are the ones its report.json records
// (so the committed matrices are the reported ones), never below the full FE
// model's, and the DOF labels are what the model READMEs promise the
// tip-contact cases (b01le .. b12te in blade1 .. blade12; q1..qm). No gmsh or ccx.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "rub/model/model_files.hpp"
#include "rubcms_test_support.hpp"

namespace fs = std::filesystem;
using rub::test::json_numbers;
using rub::test::slurp;

namespace {

const fs::path kModels = fs::path(RUB_SOURCE_DIR) / "data" / "models";

rub::LinearModel load(const fs::path& dir, bool speed) {
  rub::ModelFiles f;
  f.mass = dir / "M.mtx";
  f.stiffness = dir / "K.mtx";
  f.dofs = dir / "dofs.csv";
  if (speed) {
    f.stiffness1 = dir / "K1.mtx";
    f.omega0 = 0.0;
    f.omega1 = rub::test::json_number(slurp(dir / "report.json"), "omega1");
  }
  return rub::read_model(f);
}

// All frequencies (Hz, ascending) of the dense reduced model at speed omega.
Eigen::VectorXd frequencies(const rub::LinearModel& m, double omega) {
  const Eigen::MatrixXd k(m.stiffness_at(omega)), mass(m.mass());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(k, mass, Eigen::EigenvaluesOnly);
  REQUIRE(es.info() == Eigen::Success);
  return es.eigenvalues().cwiseMax(0.0).cwiseSqrt() / (2 * M_PI);
}

void check_report(const fs::path& dir) {
  CAPTURE(dir.string());
  const std::string report = slurp(dir / "report.json");
  const bool speed = fs::exists(dir / "K1.mtx");
  const rub::LinearModel m = load(dir, speed);
  const std::vector<double> full = json_numbers(report, "full_hz"), reduced = json_numbers(report, "reduced_hz");
  REQUIRE(full.size() >= 10);
  REQUIRE(reduced.size() == full.size());
  CHECK(m.mass().rows() == static_cast<long>(rub::test::json_number(report, "reduced_dofs")));
  const Eigen::VectorXd f = frequencies(m, 0.0);
  for (size_t i = 0; i < reduced.size(); ++i) {
    CAPTURE(i);
    CHECK(std::abs(f(static_cast<long>(i)) - reduced[i]) <= 1e-8 * reduced[i]);
    CHECK(reduced[i] >= full[i] * (1 - 1e-9));  // Rayleigh-Ritz: never below the full model
  }
  if (speed) {  // K1.mtx at omega1 gives the reported reduced frequencies there
    const std::vector<double> at_speed = json_numbers(report, "reduced_hz_1");
    const double w1 = rub::test::json_number(report, "omega1");
    REQUIRE(!at_speed.empty());
    const Eigen::VectorXd f1 = frequencies(m, w1);
    for (size_t i = 0; i < at_speed.size(); ++i) CHECK(std::abs(f1(static_cast<long>(i)) - at_speed[i]) <= 1e-8 * at_speed[i]);
    CHECK(f1(0) > f(0));  // centrifugal stiffening raises the first blade mode
  }
}

}  // namespace

TEST_CASE("every committed model loads as a case's [model] and gives its report's frequencies") {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kModels))
    if (fs::exists(e.path() / "report.json")) {
      check_report(e.path());
      ++n;
    }
  CHECK(n >= 5);  // blade_a, blade_b, bladed_disk_102, bladed_disk_172, rotor37
}

TEST_CASE("the two blade designs: five tip nodes in blade1, first frequencies within 1 %") {
  const rub::LinearModel a = load(kModels / "blade_a", false), b = load(kModels / "blade_b", false);
  for (const char* node : {"le", "c25", "c50", "c75", "te"}) {
    CAPTURE(node);
    REQUIRE(a.dofs().find(node, "x"));
    const rub::DofInfo& d = a.dofs()[*a.dofs().find(node, "x")];
    CHECK(d.partition == rub::Partition::blade);
    CHECK(d.blade == 1);
  }
  CHECK(a.dofs().find("q30"));
  const double fa = frequencies(a, 0)(0), fb = frequencies(b, 0)(0);
  CHECK(std::abs(fb - fa) < 0.01 * fa);
  CHECK(std::abs(frequencies(b, 0)(1) - frequencies(a, 0)(1)) > 0.02 * fa);  // but not the same blade
}

TEST_CASE("the 12-blade disks: b01le..b12te in blade1..blade12, modes in 'other', family-1 pairs degenerate") {
  for (const char* name : {"bladed_disk_102", "bladed_disk_172"}) {
    CAPTURE(name);
    const rub::LinearModel m = load(kModels / name, false);
    for (int k = 1; k <= 12; ++k)
      for (const char* edge : {"le", "te"}) {
        char node[8];
        std::snprintf(node, sizeof node, "b%02d%s", k, edge);
        CAPTURE(node);
        const auto at = m.dofs().find(node, "z");
        REQUIRE(at);
        CHECK(m.dofs()[*at].partition == rub::Partition::blade);
        CHECK(m.dofs()[*at].blade == k);
      }
    REQUIRE(m.dofs().find("q1"));
    CHECK(m.dofs()[*m.dofs().find("q1")].partition == rub::Partition::other);
    // Family 1 = the 12 lowest modes: ND0 and ND6 single, ND1..ND5 five degenerate pairs.
    const Eigen::VectorXd f = frequencies(m, 0);
    int pairs = 0;
    for (int i = 0; i + 1 < 12; ++i)
      if (std::abs(f(i + 1) - f(i)) < 1e-7 * f(i)) ++pairs, ++i;
    CHECK(pairs == 5);
    CHECK(f(12) > 1.5 * f(11));  // family 2 starts well above family 1
  }
}
