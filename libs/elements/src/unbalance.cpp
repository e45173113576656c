// The unbalance load (unbalance.hpp) and its declaration.

#include "rub/elements/unbalance.hpp"

#include <array>
#include <cmath>

#include "element_support.hpp"
#include "rub/elements/element_declaration.hpp"

namespace rub {
namespace {

class Unbalance final : public Element {
 public:
  explicit Unbalance(const UnbalanceParams& p)
      : dofs_{p.dof_x, p.dof_y}, me_(p.me), phase_(p.phase),
        description_(detail::describe_element(p.where, "unbalance")) {
    detail::require_non_negative(p.where, "unbalance", "me", p.me);
    detail::require_finite(p.where, "unbalance", "phase", p.phase);
    RUB_DEMAND(p.dof_x >= 0 && p.dof_y >= 0 && p.dof_x != p.dof_y);
  }
  std::span<const Index> dofs() const override { return dofs_; }
  Traits traits() const override {
    Traits t;
    t.state_independent = true;
    return t;
  }
  std::string describe() const override { return description_; }
  Status evaluate(const Step& step, ConstVec, ConstVec, const History*, Vec force, Mat* dfdq,
                  Mat* dfdv, History*) const override {
    const double a = step.to.theta + phase_;
    const double w2 = step.to.omega * step.to.omega, wd = step.to.omega_dot;
    const double c = std::cos(a), s = std::sin(a);
    force[0] = me_ * (w2 * c + wd * s);
    force[1] = me_ * (w2 * s - wd * c);
    detail::zero_jacobians(dfdq, dfdv);
    return detail::finite_or_retry(force);
  }

 private:
  std::array<Index, 2> dofs_;
  double me_, phase_;
  std::string description_;
};

std::unique_ptr<Element> build(const DeclaredParams& p) {
  UnbalanceParams s;
  const std::string node = p.node("node");
  s.dof_x = p.node_row("node", node, "x");
  s.dof_y = p.node_row("node", node, "y");
  s.me = p.number("me");
  s.phase = p.number("phase");
  s.where = p.where();
  return make_unbalance(s);
}

}  // namespace

std::unique_ptr<Element> make_unbalance(const UnbalanceParams& p) {
  return std::make_unique<Unbalance>(p);
}

const ElementDeclaration& unbalance_declaration() {
  static const ElementDeclaration d{
      .table = {.name = "unbalance",
                .summary = "rotating unbalance me at angle theta + phase on a rotor node",
                .header = "unbalance.hpp",
                .keys = {{.name = "node",
                          .kind = KeyKind::node,
                          .constraint = "has x, y DOFs",
                          .meaning = "the rotor node"},
                         {.name = "me",
                          .kind = KeyKind::number,
                          .unit = "kg m",
                          .range = decl::non_negative(),
                          .meaning = "unbalance: mass times eccentricity"},
                         {.name = "phase",
                          .kind = KeyKind::number,
                          .fallback = decl::value(0.0),
                          .unit = "rad",
                          .range = decl::finite(),
                          .meaning = "angle of the mass relative to theta"}},
                .examples = {"node = \"disk\"\nme = 2.0e-4\nphase = 0.5"}},
      .build = build};
  return d;
}

}  // namespace rub
