// The gap spring (gap_spring.hpp) and its declaration.

#include "rub/elements/gap_spring.hpp"

#include "element_support.hpp"
#include "pair_element.hpp"

namespace rub {

class GapSpring final : public detail::PairElement {
 public:
  explicit GapSpring(const GapSpringParams& p)
      : PairElement(p.dof_a, p.dof_b, p.where, "gap_spring"), gap_(p.gap), k_(p.stiffness) {
    detail::require_finite(p.where, "gap_spring", "gap", p.gap);
    detail::require_positive(p.where, "gap_spring", "stiffness", p.stiffness);
  }
  Traits traits() const override {
    Traits t;
    t.smooth = false;
    return t;
  }
  std::vector<std::string> probe_names() const override { return {"force", "contact"}; }
  void probe(const Step&, ConstVec q, ConstVec v, const History*, Vec values) const override {
    const double u = grounded() ? q[0] : q[0] - q[1];
    double d1, d2;
    values[0] = law(u, grounded() ? v[0] : v[0] - v[1], &d1, &d2);
    values[1] = u > gap_ ? 1.0 : 0.0;
  }

 private:
  double law(double u, double, double* dfdu, double* dfdw) const override {
    *dfdw = 0.0;
    if (u > gap_) {
      *dfdu = -k_;
      return -k_ * (u - gap_);
    }
    *dfdu = 0.0;
    return 0.0;
  }
  double gap_, k_;
};

std::unique_ptr<Element> make_gap_spring(const GapSpringParams& p) {
  return std::make_unique<GapSpring>(p);
}

namespace {

std::unique_ptr<Element> build(const DeclaredParams& p) {
  GapSpringParams s;
  std::tie(s.dof_a, s.dof_b) = p.dof_pair();
  s.gap = p.number("gap");
  s.stiffness = p.number("stiffness");
  s.where = p.where();
  return make_gap_spring(s);
}

}  // namespace

const ElementDeclaration& gap_spring_declaration() {
  static const ElementDeclaration d{
      .table = {.name = "gap_spring",
                .summary = "unilateral gap spring: f_a = -k (u - gap) when u > gap, else 0",
                .header = "gap_spring.hpp",
                .keys = detail::with_dof_pair({
                    {.name = "gap",
                     .kind = KeyKind::number,
                     .unit = "m",
                     .range = decl::finite(),
                     .meaning = "contact when u > gap"},
                    {.name = "stiffness",
                     .kind = KeyKind::number,
                     .unit = "N/m",
                     .range = decl::positive(),
                     .meaning = "contact stiffness k"},
                }),
                .rules = {detail::dof_pair_rule()},
                .probes = "force (N, on a), contact (0/1)",
                .examples = {"dof = \"disk.x\"\ngap = 1.0e-4\nstiffness = 1.0e7",
                             "dofs = [\"disk.y\", \"casing.y\"]\ngap = 2.0e-4\nstiffness = 5.0e6"}},
      .build = build};
  return d;
}

}  // namespace rub
