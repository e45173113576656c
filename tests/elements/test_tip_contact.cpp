// Blade-tip contact stage: kinematics, force transforms and their checks
// (PHYSICS.md sections 0, 4, 5 and 8; issue 9 item 9). Jacobians against finite
// differences are in test_tip_contact_jacobian.cpp.
#include "rub/elements/tip_contact.hpp"

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>

#include "element_test_support.hpp"
#include "rub/elements/annular_snub.hpp"
#include "rub/model/error.hpp"
#include "tip_contact_fixture.hpp"

using namespace rub;
using namespace rub::testing;

namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d er(double a) { return {std::cos(a), std::sin(a), 0.0}; }
Eigen::Vector3d et(double a) { return {-std::sin(a), std::cos(a), 0.0}; }

Eigen::VectorXd probes(const Element& e, const Step& s, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& v, const History* h = nullptr) {
  Eigen::VectorXd p(static_cast<Index>(e.probe_names().size()));
  e.probe(s, q, v, h, p);
  return p;
}

// One blade, one point at radius R, a tip node (x, y, z) in the blade's local
// frame (x radial, y tangential), no rotor node: the tip node's motion is the
// tip's.
TipContactParams one_tip(double radius, double lean) {
  TipContactParams p;
  p.blades = 1;
  p.points = {{.name = "MC", .radius = radius}};
  p.clearance = 1e-4;
  p.lean = lean;
  p.tip_nodes = {{NodeRows{0, 1, 2}}};
  p.blade_frames = {0.0};
  p.law = std::make_shared<PenaltyLaw>(1e6, 0.0);
  return p;
}

}  // namespace

TEST_CASE("exact geometry: a pure lateral tip motion u_t raises the incursion by u_t^2/(2R)") {
  const double R = 0.3;
  const TipContact e(one_tip(R, 0.0));
  for (double theta : {0.0, 1.3, -2.2}) {
    const Step s = step_at(0.0, theta, 100.0);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
    const double e0 = e.report(s, zero, zero, nullptr, 0).kinematics.incursion;
    CHECK(e0 == doctest::Approx(-1e-4).epsilon(1e-12));
    for (double ut : {1e-4, 1e-3, -1e-3, 5e-3}) {
      const Eigen::VectorXd q = Eigen::Vector3d(0.0, ut, 0.0);
      const double de = e.report(s, q, zero, nullptr, 0).kinematics.incursion - e0;
      CHECK(de == doctest::Approx(std::hypot(R, ut) - R).epsilon(1e-9));
      // Second order, no first-order part: 1.67 um for 1 mm at R = 0.3 m.
      CHECK(de == doctest::Approx(ut * ut / (2 * R)).epsilon(std::abs(ut) / R));
    }
    const double de1 =
        e.report(s, Eigen::Vector3d(0, 1e-3, 0), zero, nullptr, 0).kinematics.incursion - e0;
    CHECK(de1 == doctest::Approx(1.6667e-6).epsilon(1e-4));
    // The contact angle leads by atan(u_t / R): the tip moved forward.
    const auto r = e.report(s, Eigen::Vector3d(0, 1e-3, 0), zero, nullptr, 0);
    CHECK(r.kinematics.angle - theta == doctest::Approx(std::atan2(1e-3, R)).epsilon(1e-12));
  }
}

TEST_CASE("lean: psi > 0 digs in (radial grows with forward motion), psi = 0 has no first-order part") {
  const double R = 0.3, ut = 1e-5;
  const Step s = step_at(0.0, 0.4, 100.0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3), q = Eigen::Vector3d(0, ut, 0);
  for (double psi : {0.0, 0.3, -0.3}) {
    const TipContact e(one_tip(R, psi));
    const double de = e.report(s, q, zero, nullptr, 0).kinematics.incursion -
                      e.report(s, zero, zero, nullptr, 0).kinematics.incursion;
    // u_r' = sin(psi) u_t, u_t' = cos(psi) u_t.
    const double expected = std::hypot(R + std::sin(psi) * ut, std::cos(psi) * ut) - R;
    CHECK(de == doctest::Approx(expected).epsilon(1e-9));
    if (psi > 0) CHECK(de > 0.5 * std::sin(psi) * ut);
    if (psi < 0) CHECK(de < 0.5 * std::sin(psi) * ut);
  }
}

TEST_CASE("rigid rotor motion with clamped blades equals the virtual-blade result") {
  StageSpec dyn;
  dyn.lean = 0.25;
  StageSpec virt = dyn;
  virt.tip_nodes = 0;
  const TipContact with_blades(stage_params(dyn)), without(stage_params(virt));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Index nb = 3 * 2 * 3;  // blade DOFs in the dynamic layout
  int loaded = 0;
  for (int trial = 0; trial < 50; ++trial) {
    StageState sv = random_state(without, virt, rng);
    const Step s = step_at(0.1, kPi * unit(rng), 0.3 * unit(rng));
    // The same rotor and casing state, blades clamped (zero displacement and velocity).
    const Index nr = 5, nv = sv.q.size();
    Eigen::VectorXd q = Eigen::VectorXd::Zero(nv + nb), v = q;
    q.head(nr) = sv.q.head(nr), v.head(nr) = sv.v.head(nr);
    q.tail(nv - nr) = sv.q.tail(nv - nr), v.tail(nv - nr) = sv.v.tail(nv - nr);
    const Eigen::VectorXd fv = force_of(without, s, sv.q, sv.v), fd = force_of(with_blades, s, q, v);
    CHECK((fd.head(nr) - fv.head(nr)).norm() <= 1e-12 * (1.0 + fv.norm()));
    CHECK((fd.tail(nv - nr) - fv.tail(nv - nr)).norm() <= 1e-12 * (1.0 + fv.norm()));
    loaded += fv.norm() > 0.0;
  }
  CHECK(loaded > 10);
}

TEST_CASE("annular_snub with a radius is the tip-contact stage with one point per blade") {
  AnnularSnubParams a{.blades = 12, .stiffness = 2e6, .clearance = 1e-4, .friction = 0.15,
                      .blade_angle = 0.2, .radius = 0.3, .slip_velocity = 0.02};
  const AnnularSnub snub(a);
  TipContactParams t;
  t.blades = 12;
  t.blade_angle = 0.2;
  t.points = {{.radius = 0.3}};
  t.clearance = 1e-4;
  t.rotor = RotorRows{.x = 0, .y = 1};
  t.law = std::make_shared<PenaltyLaw>(2e6, 0.15);
  t.friction = {FrictionSense::sliding, 0.02};
  const TipContact stage(t);
  const Eigen::VectorXd q = Eigen::Vector2d(1.7e-4, -0.4e-4), v = Eigen::Vector2d(0.01, 0.02);
  const Step s = step_at(0.0, 0.7, 50.0);
  const Eigen::VectorXd f = force_of(snub, s, q, v);
  CHECK(f.norm() > 0.0);
  CHECK((f - force_of(stage, s, q, v)).norm() == 0.0);
  CHECK(snub.probe_names()[0] == "blade1.force");
  CHECK(snub.describe() == "annular_snub");
  CHECK(stage.probe_names()[4] == "blade2.force");
}

TEST_CASE("annular_snub without a radius: the projection, the R -> infinity limit of the exact geometry") {
  const double c = 1e-4;
  AnnularSnubParams a{.blades = 8, .stiffness = 2e6, .clearance = c, .friction = 0.1};
  const AnnularSnub proj(a);
  const Eigen::VectorXd q = Eigen::Vector2d(1.6e-4, 0.5e-4), v = Eigen::Vector2d::Zero();
  const Step s = step_at(0.0, 0.3, 50.0);
  const Eigen::VectorXd f_proj = force_of(proj, s, q, v);
  // Closed form of the projection: F_j = -k d_j (e_r + mu e_t), d_j = u . e_r - c.
  Eigen::Vector3d expected = Eigen::Vector3d::Zero();
  for (int j = 0; j < 8; ++j) {
    const double phi = 0.3 + 2 * kPi * j / 8;
    const double d = q[0] * std::cos(phi) + q[1] * std::sin(phi) - c;
    if (d > 0) expected += -2e6 * d * (er(phi) + 0.1 * et(phi));
  }
  CHECK((f_proj - expected.head(2)).norm() <= 1e-12 * expected.norm());
  // The exact geometry with growing radius (fixed friction sense) tends to it.
  double last = 1e300;
  for (double radius : {0.1, 1.0, 10.0, 100.0}) {
    TipContactParams t = tip_contact_params(a);
    t.points[0].radius = radius;
    const TipContact exact(t);
    const double diff = (force_of(exact, s, q, v) - f_proj).norm();
    CHECK(diff < 0.5 * last);  // first order in 1 / R
    last = diff;
  }
  CHECK(last < 1e-5 * f_proj.norm());
}

TEST_CASE("the trailing edge trails the leading edge by the stagger in the rotation sense") {
  // A narrow high spot at 1 rad; a rigid rotor; LE and TE 5.8 deg apart.
  TipContactParams p;
  p.blades = 1;
  p.points = {{.name = "LE", .angle = 0.0, .radius = 0.3},
              {.name = "TE", .angle = -0.1012, .axial = 0.02, .radius = 0.3}};
  p.clearance = 1e-4;
  p.rotor = RotorRows{.x = 0, .y = 1};
  p.profiles = {{.kind = ProfileKind::high_spot, .angle = 1.0, .width = 0.05, .height = 2e-4}};
  p.law = std::make_shared<PenaltyLaw>(1e6, 0.0);
  p.friction.sense = FrictionSense::rotation;
  const TipContact e(p);
  CHECK(e.contact_point_name(0) == "blade1.LE");
  CHECK(e.contact_point_name(1) == "blade1.TE");
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  // Sweep the rotor angle forward (positive rotation): onsets of LE, then TE.
  double on_le = NAN, on_te = NAN;
  std::vector<unsigned char> state(2);
  for (double theta = 0.5; theta < 1.5; theta += 1e-5) {
    e.contact_states(step_at(0, theta, 100.0), zero, zero, nullptr, state);
    if (std::isnan(on_le) && state[0]) on_le = theta;
    if (std::isnan(on_te) && state[1]) on_te = theta;
  }
  REQUIRE(std::isfinite(on_le));
  REQUIRE(std::isfinite(on_te));
  CHECK(on_te > on_le);
  CHECK(on_te - on_le == doctest::Approx(0.1012).epsilon(1e-3));
}

TEST_CASE("forces balance: rotor + casing = 0, the rotor moment is r x F, blades get T_B^T F") {
  for (bool centre : {false, true}) {
    StageSpec spec;
    spec.centre = centre;
    spec.ring_nodes = centre ? 0 : 6;
    const TipContactParams prm = stage_params(spec);
    const TipContact e(prm);
    std::mt19937 rng(centre ? 11 : 12);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int loaded = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const StageState st = random_state(e, spec, rng);
      const Step s = step_at(0.2, kPi * unit(rng), 0.3 * unit(rng));
      const Eigen::VectorXd f = force_of(e, s, st.q, st.v);
      const Index n = f.size();
      // Tip forces and their points' positions, from the reports.
      Eigen::Vector3d total = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
      std::vector<Eigen::Vector3d> per_blade(3, Eigen::Vector3d::Zero());
      for (int i = 0; i < e.contact_points(); ++i) {
        const auto r = e.report(s, st.q, st.v, nullptr, i);
        total += r.force;
        const TipPointParams& pt = prm.points[size_t(i % 3)];
        const double phi = s.to.theta + prm.blade_angle + 2 * kPi * (i / 3) / 3 + pt.angle;
        moment += (pt.radius * er(phi) + Eigen::Vector3d(0, 0, pt.axial)).cross(r.force);
        per_blade[size_t(i / 3)] += r.force;
      }
      loaded += total.norm() > 0.0;
      // Rotor: the force and the moments (x, y components: rx, ry).
      CHECK((f.head(3) - total).norm() <= 1e-12 * (1 + total.norm()));
      CHECK(std::abs(f[3] - moment.x()) <= 1e-12 * (1 + moment.norm()));
      CHECK(std::abs(f[4] - moment.y()) <= 1e-12 * (1 + moment.norm()));
      // Casing: the reaction, summed over its nodes.
      Eigen::Vector3d casing = Eigen::Vector3d::Zero();
      for (Index i = 5 + 18; i < n; i += 3) casing += f.segment<3>(i);
      CHECK((casing + total).norm() <= 1e-12 * (1 + total.norm()));
      // Blades: the tip nodes' model-frame forces, mapped back by the (orthogonal)
      // blade map, sum to the blade's tip forces (the weights of each point sum to 1).
      for (int k = 0; k < 3; ++k) {
        const double beta = prm.blade_angle + 2 * kPi * k / 3 + s.to.theta;
        Eigen::Matrix3d rot, lean, frame;
        rot << std::cos(beta), -std::sin(beta), 0, std::sin(beta), std::cos(beta), 0, 0, 0, 1;
        const double c = std::cos(prm.lean), sl = std::sin(prm.lean);
        lean << c, sl, 0, -sl, c, 0, 0, 0, 1;
        const double fr = prm.blade_angle + 2 * kPi * k / 3;
        frame << std::cos(fr), std::sin(fr), 0, -std::sin(fr), std::cos(fr), 0, 0, 0, 1;
        const Eigen::Matrix3d map = rot * lean * frame;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int node = 0; node < 2; ++node) sum += map * f.segment<3>(5 + 6 * k + 3 * node);
        CHECK((sum - per_blade[size_t(k)]).norm() <= 1e-12 * (1 + total.norm()));
      }
    }
    CHECK(loaded > 10);
  }
}

TEST_CASE("hade: F_z / P = tan(alpha); a centred rotor under a uniform rub has no net in-plane force") {
  const double alpha = 0.2, c = 1e-4, k = 1e6;
  for (int blades : {3, 7, 12}) {
    TipContactParams p;
    p.blades = blades;
    p.blade_angle = 0.3;
    p.points = {{.name = "LE", .angle = 0.04, .axial = -0.01, .radius = 0.3},
                {.name = "TE", .angle = -0.04, .axial = 0.01, .radius = 0.3}};
    p.clearance = c;
    p.hade = alpha;
    p.rotor = RotorRows{.x = 0, .y = 1, .z = 2, .rx = 3, .ry = 4};
    p.law = std::make_shared<PenaltyLaw>(k, 0.3);
    p.friction.sense = FrictionSense::rotation;  // friction in-plane only
    const TipContact e(p);
    // A centred rotor moved upstream: the cone closes the clearance by |z| tan(alpha).
    Eigen::VectorXd q = Eigen::VectorXd::Zero(5), v = q;
    q[2] = -3 * c / std::tan(alpha);
    const Step s = step_at(0.0, 0.77, 200.0);
    const Eigen::VectorXd f = force_of(e, s, q, v);
    for (int i = 0; i < e.contact_points(); ++i) {
      const auto r = e.report(s, q, v, nullptr, i);
      CHECK(r.kinematics.incursion == doctest::Approx(2 * c).epsilon(1e-9));
      CHECK(r.force.z() / r.load.load == doctest::Approx(std::tan(alpha)).epsilon(1e-12));
    }
    const double P = k * 2 * c;
    CHECK(std::abs(f[0]) <= 1e-9 * P);
    CHECK(std::abs(f[1]) <= 1e-9 * P);
    CHECK(f[2] == doctest::Approx(2 * blades * P * std::tan(alpha)).epsilon(1e-12));
    CHECK(std::abs(f[3]) <= 1e-9 * P * 0.3);
    CHECK(std::abs(f[4]) <= 1e-9 * P * 0.3);
  }
  // Without hade the axial motion changes nothing.
  TipContactParams p;
  p.points = {{.radius = 0.3}};
  p.clearance = c;
  p.rotor = RotorRows{.x = 0, .y = 1, .z = 2};
  p.law = std::make_shared<PenaltyLaw>(k, 0.0);
  p.friction.sense = FrictionSense::rotation;
  const TipContact flat(p);
  const Eigen::VectorXd q = Eigen::Vector3d(2 * c, 0, 0.01), qz = Eigen::Vector3d(2 * c, 0, 0);
  const Step s = step_at(0.0, 0.0, 1.0);
  CHECK((force_of(flat, s, q, q * 0) - force_of(flat, s, qz, qz * 0)).norm() == 0.0);
  CHECK(force_of(flat, s, q, q * 0)[2] == 0.0);
}

TEST_CASE("zero force and zero Jacobians while every point is open") {
  StageSpec spec;
  const TipContact e(stage_params(spec));
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Index n = static_cast<Index>(e.dofs().size());
  for (int trial = 0; trial < 30; ++trial) {
    StageState st = random_state(e, spec, rng, 0.0);
    st.q *= 0.5;  // |u| <= 1.5e-5 and the profile 2e-5 stay inside the 1e-4 clearance
    const Step s = step_at(0.0, kPi * unit(rng), 300.0);
    Eigen::VectorXd f(n);
    Eigen::MatrixXd jq(n, n), jv(n, n);
    Eigen::Ref<Eigen::MatrixXd> rq(jq), rv(jv);
    REQUIRE(e.evaluate(s, st.q, st.v, nullptr, f, &rq, &rv, nullptr) == Status::ok);
    CHECK(f.cwiseAbs().maxCoeff() == 0.0);
    CHECK(jq.cwiseAbs().maxCoeff() == 0.0);
    CHECK(jv.cwiseAbs().maxCoeff() == 0.0);
    std::vector<unsigned char> in(size_t(e.contact_points()), 1);
    e.contact_states(s, st.q, st.v, nullptr, in);
    for (unsigned char x : in) CHECK(x == 0);
  }
}

TEST_CASE("sparse and dense Jacobians agree; probes and contact states agree with the force") {
  StageSpec spec;
  const TipContact e(stage_params(spec));
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Index n = static_cast<Index>(e.dofs().size());
  std::vector<Triplet> tq, tv;
  tq.reserve(size_t(e.max_jacobian_entries()));
  tv.reserve(size_t(e.max_jacobian_entries()));
  int contacts = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const StageState st = random_state(e, spec, rng);
    const Step s = step_at(0.0, kPi * unit(rng), 0.3 * unit(rng));
    Eigen::VectorXd f(n), fs(n);
    Eigen::MatrixXd jq(n, n), jv(n, n);
    Eigen::Ref<Eigen::MatrixXd> rq(jq), rv(jv);
    REQUIRE(e.evaluate(s, st.q, st.v, nullptr, f, &rq, &rv, nullptr) == Status::ok);
    REQUIRE(e.evaluate_sparse(s, st.q, st.v, nullptr, fs, &tq, &tv, nullptr) == Status::ok);
    CHECK(static_cast<Index>(tq.size()) <= e.max_jacobian_entries());
    CHECK((f - fs).norm() == 0.0);
    Eigen::SparseMatrix<double> sq(n, n), sv(n, n);
    sq.setFromTriplets(tq.begin(), tq.end());
    sv.setFromTriplets(tv.begin(), tv.end());
    CHECK((Eigen::MatrixXd(sq) - jq).norm() <= 1e-12 * (1 + jq.norm()));
    CHECK((Eigen::MatrixXd(sv) - jv).norm() <= 1e-12 * (1 + jv.norm()));
    const Eigen::VectorXd p = probes(e, s, st.q, st.v);
    std::vector<unsigned char> in(size_t(e.contact_points()));
    e.contact_states(s, st.q, st.v, nullptr, in);
    for (int i = 0; i < e.contact_points(); ++i) {
      CHECK(p[4 * i + 2] == double(in[size_t(i)]));
      CHECK(p[4 * i] == doctest::Approx(std::max(0.0, 1e6 * p[4 * i + 1])));
      contacts += in[size_t(i)];
    }
  }
  CHECK(contacts > 10);
  CHECK(e.probe_names()[4 * 4] == "blade2.MC.force");
  CHECK(e.probe_names()[4 * 5 + 3] == "blade2.TE.friction");
}

TEST_CASE("bad input is refused at build, naming the element, the key and the constraint") {
  auto message = [](const TipContactParams& p) {
    try {
      TipContact e(p);
    } catch (const InputError& err) {
      return std::string(err.what());
    }
    return std::string("no error");
  };
  auto contains = [](const std::string& s, const std::string& part) {
    INFO(s);
    CHECK(s.find(part) != std::string::npos);
  };
  const TipContactParams ok = stage_params(StageSpec{});
  CHECK(message(ok) == "no error");
  TipContactParams p = ok;
  p.points[1].radius = 0.0;
  contains(message(p), "[element 2] points[1].radius = 0: must be > 0");
  p = ok;
  p.lean = 1.5;
  contains(message(p), "[element 2] lean = 1.5: must be within +-80 deg");
  p = ok;
  p.hade = -1.45;
  contains(message(p), "[element 2] hade = -1.45: must be within +-80 deg");
  p = ok;
  p.tip_nodes.pop_back();
  contains(message(p), "[element 2] tip_nodes = 2: give tip nodes for every blade or for none");
  p = ok;
  p.tip_nodes[1][0].y = -1;
  contains(message(p), "tip_nodes = 2: blade tip nodes need x and y DOFs");
  p = ok;
  p.rotor->y = -1;
  contains(message(p), "[element 2] rotor");
  contains(message(p), "needs x and y DOFs");
  p = ok;
  p.points[0].weights = {1.0};
  contains(message(p), "points[0].weights = 1: needs one weight per blade tip node (2)");
  p = ok;
  p.points[2].name = "LE";
  contains(message(p), "points[2].name = LE: two points share the name");
  p = ok;
  p.casing_node = NodeRows{100, 101, -1};
  contains(message(p), "give either a casing centre node or a ring");
  p = ok;
  p.ring_angles.pop_back();
  contains(message(p), "ring_angles = 5: needs one angle per ring node");
  p = ok;
  p.ring[2].x = p.rotor->x;
  contains(message(p), "a DOF appears twice");
  p = ok;
  p.clearance = -1e-4;
  contains(message(p), "clearance = -0.0001: must be >= 0");
}
