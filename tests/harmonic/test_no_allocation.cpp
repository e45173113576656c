// The residual and Jacobian evaluation loop of harmonic balance does not
// allocate: counting malloc and operator new (allocation_counter.hpp, so Eigen's
// allocations count too) see zero allocations over many evaluate() calls
// (residual, dr/dx and dr/domega) once the speed is prepared,
// with history-free elements, an element with history (marched over two
// periods) and a velocity- and speed-dependent element.

#include <doctest/doctest.h>

#include "allocation_counter.hpp"
#include "hb_models.hpp"
#include "rub/harmonic/solution.hpp"
#include "rub/harmonic/system.hpp"

using namespace rub;

TEST_CASE("evaluate() does not allocate once the speed is prepared") {
  Eigen::MatrixXd m = Eigen::Vector2d(1.0, 2.0).asDiagonal();
  Eigen::MatrixXd k{{150.0, -50.0}, {-50.0, 50.0}};
  const LinearModel model = test::dense_model(m, k);
  auto gap = make_gap_spring({0, kGround, 0.01, 1e3, ""});
  auto cubic = make_cubic_spring({0, 1, 50.0, ""});
  auto dash = make_dashpot({0, 1, 0.3, ""});
  auto load = make_harmonic_force({1, 2.0, 1.0, 0.0, ""});
  test::SpeedDamper damper(1, 0.2, 5.0);
  test::Jenkins jenkins(0, 20.0, 0.1);
  HarmonicOptions o;
  o.harmonics = 9;
  o.samples = 64;
  HarmonicSystem sys(model, {gap.get(), cubic.get(), dash.get(), load.get(), &damper, &jenkins}, o);
  const Index dim = sys.unknowns();
  Eigen::VectorXd x = 0.02 * Eigen::VectorXd::Random(dim), r(dim), dw(dim);
  Eigen::MatrixXd j(dim, dim);
  Eigen::Ref<Eigen::VectorXd> rr(r), dwr(dw);
  Eigen::Ref<Eigen::MatrixXd> jr(j);
  const double omega = 7.0;
  REQUIRE(sys.prepare(omega, true));
  REQUIRE(sys.evaluate(x, omega, rr, &jr, &dwr));
  const long before = testing::allocations();
  for (int i = 0; i < 20; ++i) {
    x[i % dim] += 1e-3;
    REQUIRE(sys.evaluate(x, omega, rr, nullptr, nullptr));
    REQUIRE(sys.evaluate(x, omega, rr, &jr, nullptr));
    REQUIRE(sys.evaluate(x, omega, rr, &jr, &dwr));
  }
  CHECK(testing::allocations() - before == 0);
  // The counter works: a new speed refactorises (sparse LU allocates).
  REQUIRE(sys.evaluate(x, omega * 1.01, rr, &jr, &dwr));
  CHECK(testing::allocations() - before > 0);
}
