#include "rub/elements/gyroscopic.hpp"

#include "element_support.hpp"
#include "rub/elements/element_declaration.hpp"

namespace rub {

Gyroscopic::Gyroscopic(const GyroscopicParams& p)
    : dofs_{p.dof_rx, p.dof_ry},
      ip_(p.polar_inertia),
      description_(detail::describe_element(p.where, "gyroscopic")) {
  detail::require_non_negative(p.where, "gyroscopic", "polar_inertia", p.polar_inertia);
  RUB_DEMAND(p.dof_rx >= 0 && p.dof_ry >= 0 && p.dof_rx != p.dof_ry);
}

Traits Gyroscopic::traits() const {
  Traits t;
  t.linear = true;
  t.speed = SpeedDependence::exact;
  t.uses_velocity = true;
  return t;
}

Status Gyroscopic::evaluate(const Step& step, ConstVec q, ConstVec v, const History*, Vec force,
                            Mat* dfdq, Mat* dfdv, History*) const {
  const double g = ip_ * step.to.omega;
  const double a = ip_ * step.to.omega_dot;
  force[0] = -g * v[1] - a * q[1];
  force[1] = g * v[0] + a * q[0];
  if (dfdq) {
    (*dfdq)(0, 0) = 0.0;
    (*dfdq)(0, 1) = -a;
    (*dfdq)(1, 0) = a;
    (*dfdq)(1, 1) = 0.0;
  }
  if (dfdv) {
    (*dfdv)(0, 0) = 0.0;
    (*dfdv)(0, 1) = -g;
    (*dfdv)(1, 0) = g;
    (*dfdv)(1, 1) = 0.0;
  }
  return detail::finite_or_retry(force);
}

bool Gyroscopic::linear_matrices(double omega, std::vector<Triplet>* damping,
                                 std::vector<Triplet>*) const {
  // f = -C v with C = Omega G, G = Ip [[0, 1], [-1, 0]].
  if (damping) {
    damping->emplace_back(dofs_[0], dofs_[1], ip_ * omega);
    damping->emplace_back(dofs_[1], dofs_[0], -ip_ * omega);
  }
  return true;
}

std::unique_ptr<Element> make_gyroscopic(const GyroscopicParams& p) {
  return std::make_unique<Gyroscopic>(p);
}

namespace {

std::unique_ptr<Element> build(const DeclaredParams& p) {
  GyroscopicParams s;
  const std::string node = p.node("node");
  s.dof_rx = p.node_row("node", node, "rx");
  s.dof_ry = p.node_row("node", node, "ry");
  const bool a = p.has("polar_inertia"), b = p.has("ip");
  if (a == b) throw p.error(a ? "ip" : "polar_inertia", "give either polar_inertia or ip (kg m^2)");
  s.polar_inertia = p.number(a ? "polar_inertia" : "ip");
  s.where = p.where();
  return make_gyroscopic(s);
}

}  // namespace

const ElementDeclaration& gyroscopic_declaration() {
  static const ElementDeclaration d{
      .table = {.name = "gyroscopic",
                .summary = "gyroscopic moments -Omega G v of a spinning disk on a rotor node",
                .header = "gyroscopic.hpp",
                .keys = {{.name = "node",
                          .kind = KeyKind::node,
                          .constraint = "has rx, ry DOFs",
                          .meaning = "the rotor node carrying the disk"},
                         {.name = "polar_inertia",
                          .kind = KeyKind::number,
                          .fallback = decl::absent("one of polar_inertia, ip"),
                          .unit = "kg m^2",
                          .range = decl::non_negative(),
                          .meaning = "polar moment of inertia Ip of the disk"},
                         {.name = "ip",
                          .kind = KeyKind::number,
                          .fallback = decl::absent("one of polar_inertia, ip"),
                          .unit = "kg m^2",
                          .range = decl::non_negative(),
                          .meaning = "the same as polar_inertia"}},
                .rules = {"give either polar_inertia or ip"},
                .examples = {"node = \"disk\"\npolar_inertia = 0.6", "node = \"disk\"\nip = 0.6"}},
      .build = build};
  return d;
}

}  // namespace rub
