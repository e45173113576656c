// Point files: writer and reader agree, the state at t = 0 follows the Fourier
// series, and malformed files are named with file:line.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "rub/cases/point_file.hpp"
#include "rub/model/error.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;

namespace {
fs::path scratch() {
  const fs::path d = rub::test::process_dir("rub_test_points_");
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST_CASE("write then read gives the same point; q(0), v(0) from the series") {
  rub::HarmonicPoint p;
  p.omega = 314.0;
  p.nu = 2;
  p.harmonics = 2;
  p.stable = false;
  p.index = 12;
  p.labels = {"disk.x", "disk.y"};
  p.coefficients.resize(2, 5);
  p.coefficients << 1e-5, 2e-4, -3e-4, 4e-6, 5e-6,  //
      -2e-5, 1.0 / 3.0, 0.125, -7e-7, 1e-300;
  const fs::path f = scratch() / "0012.toml";
  rub::write_point_file(f, p);
  const rub::HarmonicPoint r = rub::read_point_file(f);
  CHECK(r.omega == p.omega);
  CHECK(r.nu == 2);
  CHECK(r.harmonics == 2);
  CHECK_FALSE(r.stable);
  CHECK(r.index == 12);
  CHECK(r.labels == p.labels);
  CHECK((r.coefficients - p.coefficients).norm() == 0.0);  // shortest round-trip numbers

  // q(t) = c0 + sum a_k cos(k w t) + b_k sin(k w t), w = omega / nu = 157 rad/s.
  Eigen::VectorXd q, v;
  r.state_at(0.0, &q, &v);
  CHECK(q(0) == doctest::Approx(1e-5 + 2e-4 + 4e-6).epsilon(1e-14));
  CHECK(v(0) == doctest::Approx(157.0 * (-3e-4) + 2 * 157.0 * 5e-6).epsilon(1e-14));
  // At a quarter of the base period: cos(w t) = 0, sin(w t) = 1, cos(2 w t) = -1.
  r.state_at(M_PI / 2 / 157.0, &q, &v);
  CHECK(q(0) == doctest::Approx(1e-5 - 3e-4 - 4e-6).epsilon(1e-12));
  CHECK(v(0) == doctest::Approx(157.0 * (-2e-4) - 2 * 157.0 * 5e-6).epsilon(1e-12));

  // Seeding orders by the model's DOF map.
  rub::DofMap dofs({{"disk", "y", rub::Partition::rotor, -1}, {"disk", "x", rub::Partition::rotor, -1}});
  Eigen::VectorXd q0, v0;
  rub::seed_state(r, dofs, f, &q0, &v0);
  r.state_at(0.0, &q, &v);
  CHECK(q0(0) == q(1));
  CHECK(q0(1) == q(0));
  CHECK(v0(1) == v(0));
  rub::DofMap bigger({{"disk", "x", rub::Partition::rotor, -1}, {"disk", "y", rub::Partition::rotor, -1},
                      {"hub", "x", rub::Partition::rotor, -1}});
  CHECK_THROWS_WITH_AS(rub::seed_state(r, bigger, f, &q0, &v0),
                       doctest::Contains("no entry for DOF 'hub.x'"), rub::InputError);
}

TEST_CASE("malformed point files are named with file:line") {
  const fs::path f = scratch() / "bad.toml";
  std::ofstream(f) << "omega = 100.0\nharmonics = 1\n[coefficients]\n\"q1\" = [1.0, 2.0]\n";
  CHECK_THROWS_WITH_AS(rub::read_point_file(f), doctest::Contains("bad.toml:4:1: [coefficients] q1"),
                       rub::InputError);
  std::ofstream(f, std::ios::trunc) << "omega = 100.0\nharmonic = 1\n[coefficients]\n";
  CHECK_THROWS_WITH_AS(rub::read_point_file(f), doctest::Contains("harmonics: missing"),
                       rub::InputError);
  std::ofstream(f, std::ios::trunc) << "omega = 1.0\nharmonics = 0\nextra = 2\n[coefficients]\nq1 = [0.5]\n";
  CHECK_THROWS_WITH_AS(rub::read_point_file(f), doctest::Contains("bad.toml:3:1: unknown top-level key 'extra'"),
                       rub::InputError);
  CHECK_THROWS_WITH_AS(rub::read_point_file(scratch() / "missing.toml"), doctest::Contains("cannot open"),
                       rub::InputError);
}
