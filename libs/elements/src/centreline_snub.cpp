#include "rub/elements/centreline_snub.hpp"

#include <cmath>
#include <limits>

#include "element_support.hpp"
#include "rub/elements/contact_kernel.hpp"
#include "rub/elements/element_declaration.hpp"

namespace rub {

CentrelineSnub::CentrelineSnub(const CentrelineSnubParams& p)
    : dofs_{p.rotor_x, p.rotor_y, p.stator_x, p.stator_y},
      n_(p.stator_x < 0 ? 2 : 4),
      c_(p.clearance),
      k_(p.stiffness),
      mu_(p.friction),
      rho_(p.radius.value_or(0.0)),
      v_reg_(p.slip_velocity),
      regularised_(p.radius.has_value()),
      friction_{regularised_ ? FrictionSense::sliding : FrictionSense::rotation, p.slip_velocity},
      description_(detail::describe_element(p.where, "centreline_snub")) {
  const std::string type = "centreline_snub";
  detail::require_non_negative(p.where, type, "clearance", p.clearance);
  detail::require_positive(p.where, type, "stiffness", p.stiffness);
  detail::require_non_negative(p.where, type, "friction", p.friction);
  if (p.radius) detail::require_positive(p.where, type, "radius", *p.radius);
  detail::require_positive(p.where, type, "slip_velocity", p.slip_velocity);
  RUB_DEMAND((p.stator_x < 0) == (p.stator_y < 0), "stator needs both x and y or neither");
  RUB_DEMAND(p.rotor_x >= 0 && p.rotor_y >= 0);
}

Traits CentrelineSnub::traits() const {
  Traits t;
  t.smooth = false;
  t.uses_velocity = regularised_ && mu_ > 0.0;
  return t;
}

CentrelineSnub::Local CentrelineSnub::rotor_force(double omega, const Eigen::Vector2d& d,
                                                  const Eigen::Vector2d& w, Eigen::Vector2d* f,
                                                  Eigen::Matrix2d* dfdd,
                                                  Eigen::Matrix2d* dfdw) const {
  Local out;
  const double r = d.norm();
  out.incursion = r - c_;
  f->setZero();
  if (dfdd) dfdd->setZero();
  if (dfdw) dfdw->setZero();
  const PenaltyLoad load = penalty_load(k_, mu_, out.incursion);
  if (!load.contact) return out;
  const Eigen::Vector2d n = d / r;
  const Eigen::Vector2d t(-n.y(), n.x());
  const double slip = regularised_ ? omega * rho_ + w.dot(t) : 0.0;
  const FrictionDirection dir = friction_direction(friction_, omega, slip, 0.0);
  const double s = dir.t, ds = dir.dt_dvt;  // friction sense and d s / d v_slip
  out.normal = load.load;
  out.tangential = load.friction * s;
  *f = -out.normal * n - out.tangential * t;
  if (dfdd || dfdw) {
    Eigen::Matrix2d j;  // rotation by +90 degrees: t = J n
    j << 0.0, -1.0, 1.0, 0.0;
    const Eigen::Matrix2d p = (Eigen::Matrix2d::Identity() - n * n.transpose()) / r;  // dn/dd
    if (dfdd) {
      // F = -P n - F_T s t: product rule on P(R_i), F_T(R_i), n, t and (regularised) s.
      *dfdd = -((load.dload * n + load.dfriction * s * t) * n.transpose() +
                (out.normal * Eigen::Matrix2d::Identity() + load.friction * s * j) * p);
      if (regularised_) {
        const Eigen::RowVector2d dslip_dd = w.transpose() * j * p;
        *dfdd -= load.friction * ds * t * dslip_dd;
      }
    }
    if (dfdw && regularised_) *dfdw = -load.friction * ds * t * t.transpose();
  }
  return out;
}

void CentrelineSnub::relative(ConstVec q, ConstVec v, Eigen::Vector2d* d,
                              Eigen::Vector2d* w) const {
  *d = Eigen::Vector2d(q[0], q[1]);
  *w = Eigen::Vector2d(v[0], v[1]);
  if (n_ == 4) {
    *d -= Eigen::Vector2d(q[2], q[3]);
    *w -= Eigen::Vector2d(v[2], v[3]);
  }
}

Status CentrelineSnub::evaluate(const Step& step, ConstVec q, ConstVec v, const History*,
                                Vec force, Mat* dfdq, Mat* dfdv, History*) const {
  Eigen::Vector2d d, w;
  relative(q, v, &d, &w);
  Eigen::Vector2d f;
  Eigen::Matrix2d jd, jw;
  rotor_force(step.to.omega, d, w, &f, dfdq ? &jd : nullptr, dfdv ? &jw : nullptr);
  force.head<2>() = f;
  if (n_ == 4) force.tail<2>() = -f;
  // Rotor rows get +J, stator rows -J; columns: d depends on rotor +, stator -.
  auto fill = [this](Mat* out, const Eigen::Matrix2d& jac) {
    if (!out) return;
    out->topLeftCorner<2, 2>() = jac;
    if (n_ == 4) {
      out->block<2, 2>(0, 2) = -jac;
      out->block<2, 2>(2, 0) = -jac;
      out->block<2, 2>(2, 2) = jac;
    }
  };
  fill(dfdq, jd);
  fill(dfdv, jw);
  return detail::finite_or_retry(force);
}

std::vector<std::string> CentrelineSnub::probe_names() const {
  return {"normal_force", "friction_force", "incursion", "contact"};
}

void CentrelineSnub::probe(const Step& step, ConstVec q, ConstVec v, const History*,
                           Vec values) const {
  Eigen::Vector2d d, w;
  relative(q, v, &d, &w);
  Eigen::Vector2d f;
  const Local l = rotor_force(step.to.omega, d, w, &f, nullptr, nullptr);
  values[0] = l.normal;
  values[1] = l.tangential;
  values[2] = l.incursion;
  values[3] = l.incursion > 0.0 ? 1.0 : 0.0;
}

void CentrelineSnub::contact_states(const Step&, ConstVec q, ConstVec v, const History*,
                                    std::span<unsigned char> in_contact) const {
  Eigen::Vector2d d, w;
  relative(q, v, &d, &w);
  in_contact[0] = d.norm() - c_ > 0.0 ? 1 : 0;
}

double CentrelineSnub::step_hint(const Step& step, ConstVec q, ConstVec v,
                                 const History*) const {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  Eigen::Vector2d d, w;
  relative(q, v, &d, &w);
  const double r = d.norm();
  const double gap = c_ - r;
  if (!(gap > 0.0) || !(r > 0.0)) return kNone;
  const double closing = d.dot(w) / r;  // dR/dt
  if (!(closing > 0.0)) return kNone;
  const double time_to_contact = gap / closing;
  const double last = step.to.t - step.from.t;
  return time_to_contact >= 0.25 * last ? time_to_contact : kNone;
}

std::unique_ptr<Element> make_centreline_snub(const CentrelineSnubParams& p) {
  return std::make_unique<CentrelineSnub>(p);
}

namespace {

std::unique_ptr<Element> build(const DeclaredParams& p) {
  CentrelineSnubParams s;
  const std::string rotor = p.node("rotor");
  s.rotor_x = p.node_row("rotor", rotor, "x");
  s.rotor_y = p.node_row("rotor", rotor, "y");
  const std::string stator = p.node("stator");
  if (stator != "ground") {
    if (stator == rotor) throw p.error("stator", "must differ from the rotor node");
    s.stator_x = p.node_row("stator", stator, "x");
    s.stator_y = p.node_row("stator", stator, "y");
  }
  s.clearance = p.number("clearance");
  s.stiffness = p.number("stiffness");
  s.friction = p.number("friction");
  if (p.has("radius")) {
    s.radius = p.number("radius");
    s.slip_velocity = p.number("slip_velocity");
  }
  s.where = p.where();
  return make_centreline_snub(s);
}

}  // namespace

const ElementDeclaration& centreline_snub_declaration() {
  static const ElementDeclaration d{
      .table = {.name = "centreline_snub",
                .summary = "NASTRAN NLRGAP-like rotor/stator snub in the x-y plane (paper eqs 2-7)",
                .header = "centreline_snub.hpp",
                .keys = {{.name = "rotor",
                          .kind = KeyKind::node,
                          .constraint = "has x, y DOFs",
                          .meaning = "the rotor centreline node"},
                         {.name = "stator",
                          .kind = KeyKind::node,
                          .fallback = decl::value("ground"),
                          .constraint = "\"ground\" or a node with x, y DOFs, not the rotor",
                          .meaning = "what the rotor rubs against"},
                         {.name = "clearance",
                          .kind = KeyKind::number,
                          .unit = "m",
                          .range = decl::non_negative(),
                          .meaning = "radial clearance c: contact when |x_r - x_s| > c"},
                         {.name = "stiffness",
                          .kind = KeyKind::number,
                          .unit = "N/m",
                          .range = decl::positive(),
                          .meaning = "contact stiffness k"},
                         {.name = "friction",
                          .kind = KeyKind::number,
                          .fallback = decl::value(0.0),
                          .range = decl::non_negative(),
                          .meaning = "Coulomb coefficient mu"},
                         {.name = "radius",
                          .kind = KeyKind::number,
                          .fallback = decl::absent("none: friction sense sign(Omega)"),
                          .unit = "m",
                          .range = decl::positive(),
                          .meaning = "rotor surface radius: regularised Coulomb on Omega radius + whirl"},
                         {.name = "slip_velocity",
                          .kind = KeyKind::number,
                          .fallback = decl::value(1e-3, "1e-3 (with radius)"),
                          .unit = "m/s",
                          .range = decl::positive(),
                          .meaning = "regularisation velocity of the friction law (only with radius)"}},
                .probes = "normal_force (N), friction_force (N), incursion (m), contact (0/1)",
                .examples = {"rotor = \"disk\"\nclearance = 1.0e-4\nstiffness = 1.0e7\nfriction = 0.1",
                             "rotor = \"disk\"\nstator = \"casing\"\nclearance = 1.0e-4\n"
                             "stiffness = 1.0e7\nfriction = 0.1\nradius = 0.3\nslip_velocity = 1.0e-3"}},
      .build = build};
  return d;
}

}  // namespace rub
