#include <doctest/doctest.h>

#include "model_test_support.hpp"
#include "rub/model/model_files.hpp"
#include "rub/model/readers.hpp"

using namespace rub;
using rub::test::contains;
using rub::test::data_dir;
using rub::test::input_error_of;
using rub::test::write_file;

namespace {

ModelFiles files_of(const std::string& mass, const std::string& stiffness,
                    const std::string& mass_name = "", const std::string& stiffness_name = "",
                    const std::string& dofs = "") {
  ModelFiles f;
  f.mass = data_dir() / mass;
  f.stiffness = data_dir() / stiffness;
  f.mass_name = mass_name;
  f.stiffness_name = stiffness_name;
  if (!dofs.empty()) f.dofs = data_dir() / dofs;
  return f;
}

}  // namespace

TEST_CASE("the 4-DOF model loads identically from MTX, DMIG small/large field and OP4") {
  const LinearModel reference =
      read_model(files_of("chain4_m.mtx", "chain4_k.mtx", "", "", "chain4_dofs.csv"));
  const Eigen::MatrixXd m = Eigen::MatrixXd(reference.mass());
  const Eigen::MatrixXd k = Eigen::MatrixXd(reference.stiffness());
  REQUIRE(reference.size() == 4);
  CHECK(m(1, 2) == 0.125);
  CHECK(k(3, 1) == -125000.0);
  const std::vector<ModelFiles> forms = {
      files_of("chain4.pch", "chain4.pch", "MAAX", "KAAX"),
      files_of("chain4_large.pch", "chain4_large.pch", "MAAX", "KAAX"),
      files_of("chain4.pch", "chain4_large.pch", "MAAX", "KAAX", "chain4_dofs.csv"),
      files_of("chain4.op4", "chain4.op4", "MAA", "KAA", "chain4_dofs.csv"),
      files_of("chain4_sparse.op4", "chain4_sparse.op4", "MAA", "KAA", "chain4_dofs.csv"),
      files_of("chain4_m.mtx", "chain4.pch", "", "KAAX", "chain4_dofs.csv"),
      files_of("chain4_bin.op4", "chain4_bin_be.op4", "MAA", "KAA", "chain4_dofs.csv"),
  };
  for (const ModelFiles& f : forms) {
    INFO(f.mass.string() << " + " << f.stiffness.string());
    const LinearModel model = read_model(f);
    REQUIRE(model.size() == 4);
    CHECK(Eigen::MatrixXd(model.mass()) == m);  // exact: same decimals, same doubles
    CHECK(Eigen::MatrixXd(model.stiffness()) == k);
    for (Index i = 0; i < 4; ++i) CHECK(model.dofs().label(i) == reference.dofs().label(i));
  }
  // Partitions come from the CSV when one is given, else are 'other'.
  CHECK(read_model(forms[2]).dofs()[1].partition == Partition::rotor);
  CHECK(read_model(forms[0]).dofs()[1].partition == Partition::other);
}

TEST_CASE("DMIG matrices with different DOF sets are placed in their union") {
  // K covers grid 5 only, M grids 5 and 9: rows 5.x, 9.x in (grid, component) order.
  const std::string header_k = "DMIG    K              0       6       2       0\n";
  const std::string header_m = "DMIG    M              0       6       2       0\n";
  const auto path = write_file(
      "union.pch", header_k + "DMIG    K              5       1               5       1     2.0\n" +
                       header_m +
                       "DMIG    M              9       1               9       1     3.0\n" +
                       "DMIG    M              5       1               5       1     1.0\n");
  ModelFiles f;
  f.mass = f.stiffness = path;
  f.mass_name = "M";
  f.stiffness_name = "K";
  const LinearModel model = read_model(f);
  REQUIRE(model.size() == 2);
  CHECK(model.dofs().label(0) == "5.x");
  CHECK(model.dofs().label(1) == "9.x");
  CHECK(model.mass().coeff(1, 1) == 3.0);
  CHECK(model.stiffness().coeff(0, 0) == 2.0);
  CHECK(model.stiffness().coeff(1, 1) == 0.0);
}

TEST_CASE("a second stiffness and a modulus table make K(omega)") {
  const auto k1 = write_file("k1.mtx",
                             "%%MatrixMarket matrix coordinate real symmetric\n"
                             "4 4 4\n1 1 8000\n2 2 700000\n3 3 550000\n4 4 250001\n");
  ModelFiles f = files_of("chain4_m.mtx", "chain4_k.mtx", "", "", "chain4_dofs.csv");
  f.stiffness1 = k1;
  f.omega0 = 0.0;
  f.omega1 = 1000.0;
  const LinearModel model = read_model(f);
  REQUIRE(model.speed_dependent());
  // Halfway in omega^2: K = (K0 + K1) / 2.
  const double w = 1000.0 / std::sqrt(2.0);
  CHECK(model.stiffness_at(w).coeff(0, 0) == doctest::Approx(6000.0).epsilon(1e-14));
  CHECK(model.stiffness_at(w).coeff(1, 0) == doctest::Approx(-500.0).epsilon(1e-14));
  ModelFiles g = files_of("chain4_m.mtx", "chain4_k.mtx", "", "", "chain4_dofs.csv");
  g.modulus_omega = {0.0, 100.0};
  g.modulus_factor = {1.0, 0.9};
  g.modulus_partitions = {"rotor"};  // the chain has no blade partition: rows 101.x, 101.y
  const LinearModel softened = read_model(g);
  CHECK(softened.stiffness_at(50.0).coeff(1, 1) == doctest::Approx(0.95 * 350000.0).epsilon(1e-14));
  CHECK(softened.stiffness_at(50.0).coeff(1, 0) ==
        doctest::Approx(std::sqrt(0.95) * -1000.0).epsilon(1e-14));
  CHECK(softened.stiffness_at(50.0).coeff(0, 0) == 4000.0);
  CHECK(softened.stiffness_at(0.0).coeff(1, 1) == 350000.0);
}

TEST_CASE("model assembly errors name the file and what is wrong") {
  CHECK(contains(input_error_of([] { read_model(files_of("chain4_m.mtx", "chain4_k.mtx")); }),
                 "needs a DOF-map CSV"));
  CHECK(
      contains(input_error_of([] { read_model(files_of("chain4.pch", "chain4.pch", "", "KAAX")); }),
               "chain4.pch: the mass is a DMIG file: the matrix name is required"));
  CHECK(contains(input_error_of([] { read_model(files_of("chain4_m.txt", "chain4_k.mtx")); }),
                 "unknown matrix file type '.txt'"));
  const auto csv3 =
      write_file("three.csv", "index,node,component,partition\n1,q7,,\n2,101,x,\n3,101,y,\n");
  ModelFiles f = files_of("chain4_m.mtx", "chain4_k.mtx");
  f.dofs = csv3;
  CHECK(
      contains(input_error_of([&] { read_model(f); }),
               "chain4_m.mtx): a 4 x 4 matrix, but the DOF map " + csv3.string() + " has 3 rows"));
  const auto swapped = write_file("swapped.csv",
                                  "index,node,component,partition\n1,q7,,\n"
                                  "2,101,y,\n3,101,x,\n4,102,rz,\n");
  ModelFiles g = files_of("chain4.pch", "chain4.pch", "MAAX", "KAAX");
  g.dofs = swapped;
  CHECK(contains(input_error_of([&] { read_model(g); }),
                 "swapped.csv: row 2 is DOF '101.y' but the DMIG cards"));
  const auto other = write_file("other.csv",
                                "index,node,component,partition\n1,q7,,\n"
                                "2,101,x,\n3,101,y,\n4,103,rz,\n");
  ModelFiles h = files_of("chain4_m.mtx", "chain4.pch", "", "KAAX");
  h.dofs = other;
  CHECK(contains(input_error_of([&] { read_model(h); }),
                 "DOF '102.rz' of the DMIG cards is not in the DOF map"));
  // A failed LinearModel check names the source.
  const auto zero_mass = write_file("zero_mass.mtx",
                                    "%%MatrixMarket matrix coordinate real general\n"
                                    "4 4 3\n1 1 1\n2 2 1\n4 4 1\n");
  ModelFiles z = files_of("chain4_m.mtx", "chain4_k.mtx", "", "", "chain4_dofs.csv");
  z.mass = zero_mass;
  z.source = "case.toml [model]";
  CHECK(contains(input_error_of([&] { read_model(z); }),
                 "case.toml [model]: mass diagonal entry 3 (101.y)"));
}
