// The committed reduced models of data/models/ (written by rubcms from CalculiX,
// scripts/models/): each loads through the case loader's read_model as a case's
// [model] table would, its frequencies are the ones its report.json records
// (so the committed matrices are the reported ones), never below the full FE
// model's, and the DOF labels are what the model READMEs promise the
// tip-contact cases (b01le .. b12te in blade1 .. blade12; q1..qm); the bladed
// disks against CalculiX's own cyclic-symmetry model by family and nodal
// diameter. No gmsh or ccx.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>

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

// families.json "<name>": {"F,ND": hz, ...} -> (family, nd, hz), in file order.
struct FamilyMode {
  int family, nd;
  double hz;
};

std::vector<FamilyMode> family_table(const std::string& text, const std::string& name) {
  const auto begin = text.find("\"" + name + "\"");
  REQUIRE(begin != std::string::npos);
  const std::string block = text.substr(begin, text.find('}', begin) - begin);
  const std::regex entry("\"(\\d+),(\\d+)\":\\s*([0-9.eE+-]+)");
  std::vector<FamilyMode> modes;
  for (std::sregex_iterator it(block.begin(), block.end(), entry), end; it != end; ++it)
    modes.push_back({std::stoi((*it)[1]), std::stoi((*it)[2]), std::stod((*it)[3])});
  return modes;
}

// A 12-blade disk against the frequencies CalculiX's cyclic-symmetry model of the
// sector gave at generation (families.json "cyclic_hz": independent of the sector
// replication and of the reduction). The generator named each reduced mode by
// family and nodal diameter (a DFT over the blades: "reduced_hz"); each is found
// again among the committed matrices' eigenvalues (twice for nodal diameters 1-5:
// the pairs stay degenerate) and lies at or above the cyclic one (Rayleigh-Ritz
// within a nodal diameter). Returns the worst relative error per family.
std::vector<double> cyclic_errors(const std::string& name) {
  const std::string text = slurp(kModels / name / "families.json");
  const std::vector<FamilyMode> cyclic = family_table(text, "cyclic_hz");
  const std::vector<FamilyMode> reduced = family_table(text, "reduced_hz");
  REQUIRE(cyclic.size() == 21);  // 3 families x nodal diameters 0..6
  REQUIRE(reduced.size() == cyclic.size());
  const Eigen::VectorXd f = frequencies(load(kModels / name, false), 0.0);
  std::vector<double> worst(3, 0.0);
  for (size_t i = 0; i < cyclic.size(); ++i) {
    const FamilyMode &c = cyclic[i], &r = reduced[i];
    REQUIRE(r.family == c.family);
    REQUIRE(r.nd == c.nd);
    CAPTURE(c.family);
    CAPTURE(c.nd);
    const auto near = (((f.array() - r.hz).abs()) <= 1e-7 * r.hz).count();
    CHECK(near == (c.nd > 0 && c.nd < 6 ? 2 : 1));
    CHECK(r.hz >= c.hz * (1.0 - 1e-6));  // the cyclic figures carry 7 digits
    worst[c.family - 1] = std::max(worst[c.family - 1], (r.hz - c.hz) / c.hz);
  }
  return worst;
}

}  // namespace

TEST_CASE("the 12-blade disks against CalculiX's cyclic-symmetry model, by family") {
  const auto e172 = cyclic_errors("bladed_disk_172");
  INFO("172 DOFs, worst error per family: ", e172[0], " ", e172[1], " ", e172[2]);
  CHECK(e172[0] < 1e-4);  // measured 3.5e-6
  CHECK(e172[1] < 2e-3);  // 5.4e-4
  CHECK(e172[2] < 5e-3);  // 3.1e-3: all three families
  const auto e102 = cyclic_errors("bladed_disk_102");
  INFO("102 DOFs: ", e102[0], " ", e102[1], " ", e102[2]);
  CHECK(e102[0] < 2e-3);    // measured 1.3e-3
  CHECK(e102[1] < 1.5e-2);  // 9.7e-3
  CHECK(e102[2] > 5e-2);    // 0.106: the paper's three families at 102 DOFs do not hold here
}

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
