// Speed schedules: theta and omega against closed forms; tables continuous at knots.
#include "rub/elements/schedule.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>
#include <numbers>

#include "map_params.hpp"
#include "rub/model/error.hpp"
#include "rub/model/modal.hpp"
#include "scratch.hpp"

using namespace rub;
using rub::testing::MapParams;

namespace {

constexpr double kPi = std::numbers::pi;

// Composite Simpson integral of omega over [0, t]: an independent check of theta.
double quadrature_theta(const SpeedSchedule& s, double t, int n = 20000) {
  const double h = t / n;
  double sum = s.at(0.0).omega + s.at(t).omega;
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * s.at(i * h).omega;
  return sum * h / 3.0;
}

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path = rub::test::process_dir("rub_test_schedule_") / name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("constant speed: theta = phase + omega t") {
  MapParams p("[speed]");
  p.set("schedule", "constant").set("rpm", 3000.0).set("phase", 0.25);
  auto s = make_schedule(p);
  const double w = 3000.0 * 2 * kPi / 60.0;
  for (double t : {0.0, 0.013, 1.7}) {
    const Instant i = s->at(t);
    CHECK(i.t == t);
    CHECK(i.omega == doctest::Approx(w).epsilon(1e-15));
    CHECK(i.theta == doctest::Approx(0.25 + w * t).epsilon(1e-15));
    CHECK(i.omega_dot == 0.0);
  }
  MapParams hz("[speed]");
  hz.set("hz", 50.0);
  CHECK(make_schedule(hz)->at(2.0).theta == doctest::Approx(2 * kPi * 100.0).epsilon(1e-15));
}

TEST_CASE("ramp: omega linear on [start, start + duration], theta its exact integral") {
  MapParams p("[speed]");
  p.set("schedule", "ramp").set("from_hz", 10.0).set("to_hz", 30.0).set("duration", 2.0)
      .set("start", 0.5);
  auto s = make_schedule(p);
  const double w0 = 2 * kPi * 10.0, w1 = 2 * kPi * 30.0, a = (w1 - w0) / 2.0;
  auto theta = [&](double t) {
    if (t < 0.5) return w0 * t;
    if (t < 2.5) return w0 * t + 0.5 * a * (t - 0.5) * (t - 0.5);
    return w0 * 2.5 + 0.5 * a * 4.0 + w1 * (t - 2.5);
  };
  for (double t : {0.0, 0.3, 0.5, 1.0, 2.2, 2.5, 4.0, 100.0}) {
    const Instant i = s->at(t);
    CAPTURE(t);
    CHECK(i.theta == doctest::Approx(theta(t)).epsilon(1e-13));
    const double w = t < 0.5 ? w0 : (t < 2.5 ? w0 + a * (t - 0.5) : w1);
    CHECK(i.omega == doctest::Approx(w).epsilon(1e-14));
    CHECK(i.omega_dot == ((t >= 0.5 && t < 2.5) ? doctest::Approx(a) : doctest::Approx(0.0)));
  }
  CHECK(s->at(3.0).theta == doctest::Approx(quadrature_theta(*s, 3.0)).epsilon(1e-9));

  MapParams down("[speed]");
  down.set("schedule", "ramp").set("from_rpm", 600.0).set("to_omega", 0.0).set("duration", 1.0);
  auto d = make_schedule(down);
  CHECK(d->at(1.0).omega == doctest::Approx(0.0));
  CHECK(d->at(1.0).theta == doctest::Approx(0.5 * 20 * kPi).epsilon(1e-14));
}

TEST_CASE("sweep at a rate normalised to a reference: the paper's 3.5 %/s") {
  // Linear: dOmega/dt = 0.035 * Omega_ref; 45 Hz -> 55 Hz about a 50 Hz resonance.
  MapParams p("[speed]");
  p.set("schedule", "sweep").set("rate", 0.035).set("reference_hz", 50.0).set("from_hz", 45.0)
      .set("to_hz", 55.0);
  auto s = make_schedule(p);
  const double w0 = 2 * kPi * 45.0, a = 0.035 * 2 * kPi * 50.0;
  const double duration = 2 * kPi * 10.0 / a;  // 5.714 s
  CHECK(s->at(1.0).omega_dot == doctest::Approx(a).epsilon(1e-14));
  CHECK(s->at(duration).omega == doctest::Approx(2 * kPi * 55.0).epsilon(1e-13));
  CHECK(s->at(duration + 1.0).omega == doctest::Approx(2 * kPi * 55.0).epsilon(1e-13));
  CHECK(s->at(2.0).theta == doctest::Approx(w0 * 2.0 + a * 2.0).epsilon(1e-14));
  CHECK(s->at(duration + 1.0).theta ==
        doctest::Approx(quadrature_theta(*s, duration + 1.0, 40000)).epsilon(1e-9));

  // Given a duration instead, and sweeping down with a negative rate.
  MapParams q("[speed]");
  q.set("schedule", "sweep").set("rate", -0.1).set("reference_omega", 100.0)
      .set("from_omega", 100.0).set("duration", 3.0);
  auto d = make_schedule(q);
  CHECK(d->at(3.0).omega == doctest::Approx(70.0).epsilon(1e-14));
  CHECK(d->at(3.0).theta == doctest::Approx(300.0 - 0.5 * 10.0 * 9.0).epsilon(1e-14));

  // Exponential: Omega = Omega0 exp(r t), theta = Omega0 (exp(r t) - 1) / r.
  MapParams e("[speed]");
  e.set("schedule", "sweep").set("law", "exponential").set("rate", 0.035).set("from_omega", 200.0)
      .set("to_omega", 240.0);
  auto x = make_schedule(e);
  const double r = 0.035, tend = std::log(1.2) / r;
  for (double t : {0.0, 1.0, 3.3, tend}) {
    CAPTURE(t);
    CHECK(x->at(t).omega == doctest::Approx(200.0 * std::exp(r * t)).epsilon(1e-13));
    CHECK(x->at(t).theta == doctest::Approx(200.0 * std::expm1(r * t) / r).epsilon(1e-13));
  }
  CHECK(x->at(tend + 2.0).omega == doctest::Approx(240.0).epsilon(1e-13));
  CHECK(x->at(2.0).omega_dot == doctest::Approx(r * x->at(2.0).omega).epsilon(1e-14));
}

TEST_CASE("table: monotone cubic, exact theta per segment, continuous at the knots") {
  const auto file = write_file("rub_test_speed_table.csv",
                               "t,rpm\n0.0,0\n0.5,600\n1.0,1800\n1.5,1800\n3.0,3000\n4.0,2400\n");
  MapParams p("[speed]", file.parent_path());
  p.set("schedule", "table").set("file", file.filename().string());
  auto s = make_schedule(p);
  const std::vector<double> t = {0.0, 0.5, 1.0, 1.5, 3.0, 4.0};
  const std::vector<double> rpm = {0, 600, 1800, 1800, 3000, 2400};
  const double c = 2 * kPi / 60.0;
  for (size_t i = 0; i < t.size(); ++i) {
    CAPTURE(i);
    CHECK(s->at(t[i]).omega == doctest::Approx(rpm[i] * c).epsilon(1e-13));
    // Continuity of omega and theta at the knot.
    const double e = 1e-9;
    const Instant lo = s->at(t[i] - e), hi = s->at(t[i] + e);
    CHECK(std::abs(hi.omega - lo.omega) < 1e-9 * 3000 * c * 100);
    CHECK(std::abs(hi.theta - lo.theta) <= 2 * e * 3000 * c + 1e-12);
  }
  // Monotone: no overshoot between knots (flat between 1.0 and 1.5, within the data elsewhere).
  for (double tt = 0.0; tt < 4.0; tt += 0.001) {
    const double w = s->at(tt).omega;
    CHECK(w >= -1e-12);
    CHECK(w <= 3000 * c * (1 + 1e-12));
    if (tt > 1.0 && tt < 1.5) CHECK(w == doctest::Approx(1800 * c).epsilon(1e-13));
  }
  // theta is the exact integral: against fine quadrature; omega_dot against differences.
  CHECK(s->at(4.0).theta == doctest::Approx(quadrature_theta(*s, 4.0, 80000)).epsilon(1e-9));
  CHECK(s->at(5.0).theta - s->at(4.0).theta == doctest::Approx(2400 * c).epsilon(1e-12));
  for (double tt : {0.2, 0.7, 2.0, 3.5}) {
    const double h = 1e-6;
    CHECK(s->at(tt).omega_dot ==
          doctest::Approx((s->at(tt + h).omega - s->at(tt - h).omega) / (2 * h)).epsilon(1e-6));
  }
  // Linear data is reproduced exactly: the table equals the ramp's closed form.
  auto lin = table_speed({1.0, 2.0, 4.0}, {10.0, 20.0, 40.0});
  auto ramp = ramp_speed(10.0, 40.0, 3.0, 1.0);
  for (double tt : {0.5, 1.5, 2.0, 3.7, 4.0, 6.0}) {
    CAPTURE(tt);
    CHECK(lin->at(tt).omega == doctest::Approx(ramp->at(tt).omega).epsilon(1e-14));
    CHECK(lin->at(tt).theta == doctest::Approx(ramp->at(tt).theta).epsilon(1e-14));
  }
  std::filesystem::remove(file);
}

TEST_CASE("bad [speed] tables name the key, bad files the line") {
  MapParams two("[speed]");
  two.set("omega", 1.0).set("hz", 2.0);
  CHECK_THROWS_WITH_AS(make_schedule(two), doctest::Contains("[speed] omega = 1: give only one"),
                       InputError);
  MapParams none("[speed]");
  none.set("schedule", "ramp").set("from_hz", 1.0).set("duration", 1.0);
  CHECK_THROWS_WITH_AS(make_schedule(none), doctest::Contains("to_hz"), InputError);
  MapParams neg("[speed]");
  neg.set("schedule", "ramp").set("from_hz", 1.0).set("to_hz", 2.0).set("duration", -1.0);
  CHECK_THROWS_WITH_AS(make_schedule(neg), doctest::Contains("duration = -1: must be > 0"),
                       InputError);
  MapParams both("[speed]");
  both.set("schedule", "sweep").set("rate", 0.035).set("from_hz", 40.0).set("to_hz", 50.0)
      .set("reference_hz", 45.0).set("duration", 2.0);
  CHECK_THROWS_AS(make_schedule(both), InputError);
  MapParams kind("[speed]");
  kind.set("schedule", "wobble").set("omega", 1.0);
  CHECK_THROWS_WITH_AS(make_schedule(kind), doctest::Contains("schedule = \"wobble\""), InputError);

  const auto file = write_file("rub_test_bad_speed.csv", "t,omega\n0,1\n1,2\n0.5,3\n");
  CHECK_THROWS_WITH_AS(read_speed_table(file), doctest::Contains("rub_test_bad_speed.csv:4"),
                       InputError);
  std::filesystem::remove(file);
}

TEST_CASE("a linear sweep names its reference: a speed or a mode of the model, never a default") {
  // Without a reference the rate has no meaning (the paper: "normalised to the
  // resonance frequency"); before, it silently took the start speed.
  MapParams none("[speed]");
  none.set("schedule", "sweep").set("rate", 0.035).set("from_hz", 45.0).set("to_hz", 55.0);
  CHECK_THROWS_WITH_AS(make_schedule(none),
                       doctest::Contains("[speed] reference_hz: is required for a linear sweep"),
                       InputError);
  // A given speed is reported with the schedule.
  MapParams hz("[speed]");
  hz.set("schedule", "sweep").set("rate", 0.035).set("from_hz", 45.0).set("to_hz", 55.0)
      .set("reference_hz", 50.0);
  const auto given = make_schedule(hz);
  REQUIRE(given->sweep_reference());
  CHECK(given->sweep_reference()->omega == doctest::Approx(2 * kPi * 50.0).epsilon(1e-15));
  CHECK(given->sweep_reference()->rate == 0.035);
  CHECK(given->sweep_reference()->source == "reference_hz = 50");
  CHECK(given->describe().find("0.035 /s of 314.159") != std::string::npos);
  CHECK(!constant_speed(3.0)->sweep_reference());

  // A mode: two DOFs, w = 100 and 300 rad/s; mode 2 at engine order 6 resonates at
  // 50 rad/s, so the sweep runs at 0.035 * 50 rad/s^2 and records reference_omega.
  std::vector<DofInfo> dofs{{"a", "x"}, {"b", "x"}};
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(2, 2), m = Eigen::MatrixXd::Identity(2, 2);
  k(0, 0) = 1.0e4;
  k(1, 1) = 9.0e4;
  const LinearModel model(m.sparseView(), k.sparseView(), DofMap(dofs));
  MapParams mode("[speed]");
  mode.set("schedule", "sweep").set("rate", 0.035).set("from_omega", 40.0).set("to_omega", 60.0)
      .set("reference_mode", 2L).set("reference_order", 6.0);
  const auto s = make_schedule(mode, &model);
  REQUIRE(s->sweep_reference());
  CHECK(s->sweep_reference()->omega == doctest::Approx(50.0).epsilon(1e-12));
  CHECK(s->at(1.0).omega_dot == doctest::Approx(0.035 * 50.0).epsilon(1e-12));
  CHECK(s->sweep_reference()->source.find("mode 2 (47.7") == 0);
  CHECK(s->sweep_reference()->source.find("at engine order 6") != std::string::npos);
  CHECK(mode.defaults().count("reference_omega") == 1);
  // A resolved case carries both: they must still agree (here the model changed).
  mode.set("reference_omega", 50.0);
  CHECK_NOTHROW(make_schedule(mode, &model));
  mode.set("reference_omega", 55.0);
  CHECK_THROWS_WITH_AS(make_schedule(mode, &model),
                       doctest::Contains("disagrees with reference_mode = 2"), InputError);
  MapParams far("[speed]");
  far.set("schedule", "sweep").set("rate", 0.035).set("from_omega", 40.0).set("duration", 1.0)
      .set("reference_mode", 3L);
  CHECK_THROWS_WITH_AS(make_schedule(far, &model), doctest::Contains("the model has 2 modes"),
                       InputError);
  CHECK_THROWS_WITH_AS(make_schedule(far), doctest::Contains("needs the model"), InputError);
  // An exponential sweep is normalised to the current speed: a reference is an error.
  MapParams e("[speed]");
  e.set("schedule", "sweep").set("law", "exponential").set("rate", 0.035).set("from_omega", 200.0)
      .set("to_omega", 240.0).set("reference_hz", 50.0);
  CHECK_THROWS_WITH_AS(make_schedule(e), doctest::Contains("not used by an exponential sweep"),
                       InputError);
}

TEST_CASE("the Campbell crossing of a speed-dependent model") {
  // One DOF, K(W) = 1e4 (1 + W^2 / 1e4): w(W)^2 = 1e4 + W^2 (unit mass). Engine
  // order 2: 2 W = sqrt(1e4 + W^2), W = 100 / sqrt(3).
  std::vector<DofInfo> dofs{{"a", "x"}};
  Eigen::MatrixXd k0 = Eigen::MatrixXd::Constant(1, 1, 1.0e4);
  Eigen::MatrixXd k1 = Eigen::MatrixXd::Constant(1, 1, 2.0e4);
  const LinearModel model(Eigen::MatrixXd::Identity(1, 1).sparseView(), k0.sparseView(),
                          DofMap(dofs), SpeedStiffness{k1.sparseView(), 0.0, 100.0, {}, {}});
  double hz = 0.0;
  const double w = mode_crossing_speed(model, 1, 2.0, "[speed]", &hz);
  CHECK(w == doctest::Approx(100.0 / std::sqrt(3.0)).epsilon(1e-11));
  CHECK(hz == doctest::Approx(2.0 * w / (2 * kPi)).epsilon(1e-11));
}
