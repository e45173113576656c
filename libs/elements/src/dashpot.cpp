// The dashpot (dashpot.hpp) and its declaration.

#include "rub/elements/dashpot.hpp"

#include "element_support.hpp"
#include "pair_element.hpp"

namespace rub {

class Dashpot final : public detail::PairElement {
 public:
  explicit Dashpot(const DashpotParams& p)
      : PairElement(p.dof_a, p.dof_b, p.where, "dashpot"), c_(p.c) {
    detail::require_non_negative(p.where, "dashpot", "c", p.c);
  }
  Traits traits() const override {
    Traits t;
    t.linear = true;
    t.uses_velocity = true;
    return t;
  }
  bool linear_matrices(double, std::vector<Triplet>* damping,
                       std::vector<Triplet>*) const override {
    if (damping) {
      damping->emplace_back(a(), a(), c_);
      if (!grounded()) {
        damping->emplace_back(a(), b(), -c_);
        damping->emplace_back(b(), a(), -c_);
        damping->emplace_back(b(), b(), c_);
      }
    }
    return true;
  }

 private:
  double law(double, double w, double* dfdu, double* dfdw) const override {
    *dfdu = 0.0;
    *dfdw = -c_;
    return -c_ * w;
  }
  double c_;
};

std::unique_ptr<Element> make_dashpot(const DashpotParams& p) {
  return std::make_unique<Dashpot>(p);
}

namespace {

std::unique_ptr<Element> build(const DeclaredParams& p) {
  DashpotParams s;
  std::tie(s.dof_a, s.dof_b) = p.dof_pair();
  s.c = p.number("c");
  s.where = p.where();
  return make_dashpot(s);
}

}  // namespace

const ElementDeclaration& dashpot_declaration() {
  static const ElementDeclaration d{
      .table = {.name = "dashpot",
                .summary = "linear dashpot f_a = -c (v_a - v_b)",
                .header = "dashpot.hpp",
                .keys = detail::with_dof_pair({
                    {.name = "c",
                     .kind = KeyKind::number,
                     .unit = "N s/m",
                     .range = decl::non_negative(),
                     .meaning = "damping coefficient"},
                }),
                .rules = {detail::dof_pair_rule()},
                .examples = {"dof = \"disk.x\"\nc = 20.0",
                             "dofs = [\"disk.y\", \"ground\"]\nc = 20.0"}},
      .build = build};
  return d;
}

}  // namespace rub
