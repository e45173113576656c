// The table force: linear interpolation, held outside the table; the file named in errors.
#include "rub/elements/table_force.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "element_test_support.hpp"
#include "map_params.hpp"
#include "rub/elements/factory.hpp"
#include "scratch.hpp"

using namespace rub;
using namespace rub::testing;

TEST_CASE("table force: linear interpolation, held outside the table") {
  const auto file = rub::test::process_dir("rub_test_force_") / "force.csv";
  std::ofstream(file) << "t,force\n0.0,0.0\n1.0,10.0\n3.0,-10.0\n";
  Eigen::MatrixXd mm = Eigen::MatrixXd::Identity(2, 2);
  const LinearModel model = model_of({"disk.x", "disk.y"}, mm, mm);
  MapParams p("[element 4]", file.parent_path());
  p.set("type", "table_force").set("dof", "disk.y").set("file", file.filename().string())
      .set("scale", 2.0);
  auto f = make_element(p, model);
  REQUIRE(f->dofs()[0] == 1);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(1), v = q;
  CHECK(force_of(*f, step_at(-1.0, 0, 0), q, v)[0] == 0.0);
  CHECK(force_of(*f, step_at(0.5, 0, 0), q, v)[0] == doctest::Approx(10.0));
  CHECK(force_of(*f, step_at(2.0, 0, 0), q, v)[0] == doctest::Approx(0.0));
  CHECK(force_of(*f, step_at(2.5, 0, 0), q, v)[0] == doctest::Approx(-10.0));
  CHECK(force_of(*f, step_at(9.0, 0, 0), q, v)[0] == doctest::Approx(-20.0));
  std::filesystem::remove(file);

  MapParams missing("[element 4]", file.parent_path());
  missing.set("type", "table_force").set("dof", "disk.y").set("file", "no_such_file.csv");
  CHECK_THROWS_WITH_AS(make_element(missing, model), doctest::Contains("no_such_file.csv"),
                       InputError);
}
