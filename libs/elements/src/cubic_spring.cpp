// The cubic spring (cubic_spring.hpp) and its declaration.

#include "rub/elements/cubic_spring.hpp"

#include "element_support.hpp"
#include "pair_element.hpp"

namespace rub {

class CubicSpring final : public detail::PairElement {
 public:
  explicit CubicSpring(const CubicSpringParams& p)
      : PairElement(p.dof_a, p.dof_b, p.where, "cubic_spring"), k3_(p.k3) {
    detail::require_finite(p.where, "cubic_spring", "k3", p.k3);
  }
  Traits traits() const override { return Traits{}; }
  std::vector<std::string> probe_names() const override { return {"force"}; }
  void probe(const Step&, ConstVec q, ConstVec, const History*, Vec values) const override {
    double d1, d2;
    values[0] = law(grounded() ? q[0] : q[0] - q[1], 0.0, &d1, &d2);
  }

 private:
  double law(double u, double, double* dfdu, double* dfdw) const override {
    *dfdu = -3.0 * k3_ * u * u;
    *dfdw = 0.0;
    return -k3_ * u * u * u;
  }
  double k3_;
};

std::unique_ptr<Element> make_cubic_spring(const CubicSpringParams& p) {
  return std::make_unique<CubicSpring>(p);
}

namespace {

std::unique_ptr<Element> build(const DeclaredParams& p) {
  CubicSpringParams s;
  std::tie(s.dof_a, s.dof_b) = p.dof_pair();
  s.k3 = p.number("k3");
  s.where = p.where();
  return make_cubic_spring(s);
}

}  // namespace

const ElementDeclaration& cubic_spring_declaration() {
  static const ElementDeclaration d{
      .table = {.name = "cubic_spring",
                .summary = "cubic spring f_a = -k3 u^3 on a DOF or between two",
                .header = "cubic_spring.hpp",
                .keys = detail::with_dof_pair({
                    {.name = "k3",
                     .kind = KeyKind::number,
                     .unit = "N/m^3",
                     .range = decl::finite(),
                     .meaning = "cubic stiffness (negative softens)"},
                }),
                .rules = {detail::dof_pair_rule()},
                .probes = "force (N, on a)",
                .examples = {"dof = \"disk.x\"\nk3 = 1.0e12",
                             "dofs = [\"disk.x\", \"casing.x\"]\nk3 = -1.0e10"}},
      .build = build};
  return d;
}

}  // namespace rub
