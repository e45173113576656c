#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "model_test_support.hpp"
#include "rub/model/calculix.hpp"

using namespace rub;
using test::contains;
using test::input_error_of;
using test::write_file;

namespace {

std::filesystem::path brick(const char* ext) { return test::data_dir() / "ccx_brick" / (std::string("brick") + ext); }

}  // namespace

TEST_CASE("ccx's own .sti/.mas/.dof of a clamped brick column: removed DOFs, explicit zeros, frequencies") {
  // tests/model/data/ccx_brick: ccx 2.20 wrote these for brick.inp (root nodes 1-4 clamped,
  // node 5 held in y only). Its printed frequencies (brick.dat), Hz:
  const double ccx_hz[] = {6277.571, 6998.781, 22718.21, 33472.32, 33554.98, 38939.54};
  const CalculixMatrices m = read_calculix_matrices(brick(""));
  REQUIRE(m.dofs.size() == 47);  // 16 free nodes x 3, less 5.y
  CHECK(m.dofs.label(0) == "5.x");
  CHECK(m.dofs.label(1) == "5.z");
  CHECK_FALSE(m.dofs.find("5.y").has_value());
  CHECK_FALSE(m.dofs.has_node("1"));
  CHECK(m.dofs.label(46) == "20.z");
  // Full symmetric storage; the mass's explicit zeros (most of its pattern) are dropped.
  const Eigen::MatrixXd k = Eigen::MatrixXd(m.stiffness), mass = Eigen::MatrixXd(m.mass);
  CHECK((k - k.transpose()).cwiseAbs().maxCoeff() == 0.0);
  CHECK((mass - mass.transpose()).cwiseAbs().maxCoeff() == 0.0);
  CHECK(m.mass.nonZeros() < m.stiffness.nonZeros() / 2);
  for (Index j = 0; j < m.mass.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(m.mass, j); it; ++it) CHECK(it.value() != 0.0);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> s(k, mass);
  for (int j = 0; j < 6; ++j) {
    const double hz = std::sqrt(s.eigenvalues()(j)) / (2.0 * std::numbers::pi);
    CHECK(std::abs(hz - ccx_hz[j]) <= 6e-7 * ccx_hz[j]);  // ccx prints 7 digits
  }
  // Any of the three files names the job.
  CHECK(read_calculix_matrices(brick(".sti")).dofs.size() == 47);
}

TEST_CASE("a CalculiX matrix file out of order still reads; bad lines are errors with their line") {
  const auto dof = write_file("j.dof", "1.1\n1.2\n2.1\n");
  (void)dof;
  const auto unsorted = write_file("u.sti", "1 2 -1.5\n1 1 4.0\n3 3 2.0\n2 2 3.0\n");
  const SparseMatrix a = read_calculix_matrix(unsorted, 3);
  CHECK(a.coeff(0, 0) == 4.0);
  CHECK(a.coeff(0, 1) == -1.5);
  CHECK(a.coeff(1, 0) == -1.5);
  CHECK(a.coeff(2, 2) == 2.0);
  CHECK(a.nonZeros() == 5);
  auto error = [](const std::string& text) {
    const auto p = write_file("bad.sti", text);
    return input_error_of([&] { read_calculix_matrix(p, 3); });
  };
  CHECK(contains(error("1 1 1.0\n2 1 0.5\n"), "bad.sti:2: entry (2, 1) is below the diagonal"));
  CHECK(contains(error("1 1 1.0\n1 1 2.0\n"), "bad.sti:2: entry (1, 1) appears twice (first on line 1)"));
  CHECK(contains(error("1 2 1.0\n2 2 2.0\n1 2 3.0\n"), "appears twice"));
  CHECK(contains(error("1 4 1.0\n"), "outside the 3 DOFs"));
  CHECK(contains(error("1 1\n"), "bad.sti:1: expected 'row col value'"));
  CHECK(contains(error("1 1 nan\n"), "not finite"));
  CHECK(contains(error("1 1 x\n"), "expected a number"));
  CHECK(contains(error("0 1 1.0\n"), "1-based integer"));
  CHECK(contains(error("1 1 1.0\n2 2 1.0"), "bad.sti:2"));  // cut short: no line end
}

TEST_CASE("a .dof file: labels, components 1..6, errors") {
  const DofMap d = read_calculix_dofs(write_file("a.dof", "7.1\n7.2\n9.3\n9.6\n"));
  REQUIRE(d.size() == 4);
  CHECK(d.label(3) == "9.rz");
  CHECK(d[0].partition == Partition::other);
  CHECK(contains(input_error_of([] { read_calculix_dofs(write_file("b.dof", "7.1\n7.7\n")); }),
                 "b.dof:2: component 7"));
  CHECK(contains(input_error_of([] { read_calculix_dofs(write_file("c.dof", "7.1\nx.1\n")); }),
                 "c.dof:2: label 'x.1'"));
  CHECK(contains(input_error_of([] { read_calculix_dofs(write_file("d.dof", "7.1\n7.1\n")); }),
                 "appears twice"));
  CHECK(contains(input_error_of([] { read_calculix_matrices(test::scratch_dir() / "nothing"); }),
                 "file not found"));
}

TEST_CASE("the deck reader: nodes, node sets (GENERATE, sets of sets, any case), sections, model lines") {
  const CalculixDeck d = read_calculix_deck(brick(".inp"));
  CHECK(d.nodes.size() == 20);
  CHECK(d.nodes.at(19).isApprox(Eigen::Vector3d(10, 10, 40)));
  REQUIRE(d.node_set("root"));
  CHECK(*d.node_set("ROOT") == std::vector<long long>{1, 2, 3, 4});
  CHECK(*d.node_set("Tip") == std::vector<long long>{17, 18, 19, 20});
  CHECK(d.set_names.at("CORNER") == "Corner");
  CHECK(d.node_set("nothing") == nullptr);
  CHECK(d.section_elsets == std::vector<std::string>{"EALL"});
  CHECK(d.has_step);
  CHECK(d.model_lines.back().rfind("*SOLID SECTION", 0) == 0);

  // Includes: relative to the top deck's folder (ccx's working directory), nested too.
  std::filesystem::create_directories(test::scratch_dir() / "sub");
  write_file("sub/nodes.inp", "*NODE, NSET=A\n1, 0, 0, 0\n2, 1, 0, 0\n*INCLUDE, INPUT=sub/more.inp\n");
  write_file("sub/more.inp", "*NODE\n3, 2, 0, 0\n*NSET, NSET=B, GENERATE\n1, 3, 2\n");
  const auto top = write_file("top.inp",
                              "** a comment\n*INCLUDE, INPUT=sub/nodes.inp\n*NSET, NSET=C\nB, 2, 2\n"
                              "*Shell Section, elset=shells, material=m\n*STEP\n*NSET, NSET=late\n1\n");
  const CalculixDeck t = read_calculix_deck(top);
  CHECK(t.nodes.size() == 3);
  CHECK(*t.node_set("a") == std::vector<long long>{1, 2});
  CHECK(*t.node_set("b") == std::vector<long long>{1, 3});
  CHECK(*t.node_set("c") == std::vector<long long>{1, 3, 2});  // each node once, first position kept
  CHECK(t.node_set("late") == nullptr);                        // after *STEP: not read
  CHECK(t.section_elsets == std::vector<std::string>{"shells"});
  REQUIRE(t.includes.size() == 2);
  CHECK(t.includes[0].line == 2);
  CHECK(t.includes[1].line == 0);
  CHECK(t.includes[1].resolved == (test::scratch_dir() / "sub" / "more.inp").lexically_normal());
  CHECK(t.model_lines.size() == 5);
}

TEST_CASE("deck errors name the file and line") {
  auto error = [](const std::string& text) {
    const auto p = write_file("bad.inp", text);
    return input_error_of([&] { read_calculix_deck(p); });
  };
  CHECK(contains(error("*INCLUDE, INPUT=nowhere.inp\n"), "bad.inp:1: *INCLUDE, INPUT=nowhere.inp: file not found"));
  CHECK(contains(error("*NODE\n1, 0, x, 0\n"), "bad.inp:2: *NODE coordinate 'x'"));
  CHECK(contains(error("*NODE\nz, 0, 0, 0\n"), "bad.inp:2: *NODE line"));
  CHECK(contains(error("*NSET, NSET=a\n1, other\n"), "bad.inp:2: *NSET entry 'other'"));
  CHECK(contains(error("*NSET, NSET=a, GENERATE\n5, 1\n"), "bad.inp:2: *NSET, GENERATE"));
  CHECK(contains(error("*NSET\n1\n"), "bad.inp:1: *NSET without NSET=name"));
  CHECK(contains(input_error_of([] { read_calculix_deck(test::scratch_dir() / "none.inp"); }), "file not found"));
}

TEST_CASE("deck bounds (fuzz_calculix_deck): a huge GENERATE, an *INCLUDE cycle end in one error") {
  auto error = [](const std::string& text) {
    const auto p = write_file("bounded.inp", text);
    return input_error_of([&] { read_calculix_deck(p); });
  };
  // 10^18 ids: before the bound the reader looped (and overflowed at LLONG_MAX).
  CHECK(contains(error("*NSET, NSET=a, GENERATE\n1, 1000000000000000000, 1\n"),
                 "bounded.inp:2: the node sets would hold more than 10000000 nodes"));
  CHECK(contains(error("*NSET, NSET=a, GENERATE\n1, 9223372036854775807, 1\n"), "bounded.inp:2:"));
  CHECK(contains(error("*NSET, NSET=a, GENERATE\n-5, 3\n"), "1 <= first <= last"));
  // A deck that includes itself (directly, or through another file) would be read 16 deep.
  CHECK(contains(error("*NODE\n1, 0, 0, 0\n*INCLUDE, INPUT=bounded.inp\n"), "*INCLUDE cycle"));
  write_file("cycle_b.inp", "*INCLUDE, INPUT=./bounded.inp\n");
  CHECK(contains(error("*INCLUDE, INPUT=cycle_b.inp\n"), "*INCLUDE cycle"));
  // The same file included twice one after the other is no cycle.
  write_file("twice.inp", "*NODE\n7, 1, 2, 3\n");
  const auto ok = write_file("bounded.inp", "*INCLUDE, INPUT=twice.inp\n*INCLUDE, INPUT=twice.inp\n");
  CHECK(read_calculix_deck(ok).nodes.size() == 1);
}
