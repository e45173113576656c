// The harmonic force (harmonic_force.hpp) and its declaration.

#include "rub/elements/harmonic_force.hpp"

#include <cmath>

#include "element_support.hpp"
#include "rub/elements/element_declaration.hpp"
#include "rub/elements/periodicity.hpp"

namespace rub {

class HarmonicForce final : public Element, public HarmonicFreeze {
 public:
  explicit HarmonicForce(const HarmonicForceParams& p)
      : dof_(p.dof),
        amplitude_(p.amplitude),
        order_(p.order),
        phase_(p.phase),
        describe_(detail::describe_element(p.where, "harmonic_force")) {
    if (p.dof < 0)
      detail::bad_param(p.where, "harmonic_force", "dof", static_cast<double>(p.dof),
                        "must be a model row");
    detail::require_finite(p.where, "harmonic_force", "amplitude", p.amplitude);
    detail::require_finite(p.where, "harmonic_force", "order", p.order);
    detail::require_finite(p.where, "harmonic_force", "phase", p.phase);
  }
  std::span<const Index> dofs() const override { return {&dof_, 1}; }
  Traits traits() const override {
    Traits t;
    t.state_independent = true;
    t.periodic = order_ == std::round(order_);  // over one revolution
    return t;
  }
  // Periodic over `revolutions` revolutions when order * revolutions is an integer
  // (a fractional order needs [harmonic] nu: order 0.5 with nu = 2).
  std::string aperiodic_reason(int revolutions) const override {
    const double k = order_ * revolutions;
    if (k == std::round(k)) return {};
    return describe_ + " order = " + detail::format_number(order_) +
           ": cos(order theta) is not periodic over the " + std::to_string(revolutions) +
           " revolution(s) harmonic balance samples ([harmonic] nu = " +
           std::to_string(revolutions) + "); order * nu must be an integer";
  }
  std::unique_ptr<Element> frozen(std::optional<double>) const override { return nullptr; }
  std::string describe() const override { return describe_; }
  Status evaluate(const Step& step, ConstVec, ConstVec, const History*, Vec force, Mat* dfdq,
                  Mat* dfdv, History*) const override {
    force[0] = amplitude_ * std::cos(order_ * step.to.theta + phase_);
    detail::zero_jacobians(dfdq, dfdv);
    return std::isfinite(force[0]) ? Status::ok : Status::retry;
  }

 private:
  Index dof_;
  double amplitude_, order_, phase_;
  std::string describe_;
};

std::unique_ptr<Element> make_harmonic_force(const HarmonicForceParams& p) {
  return std::make_unique<HarmonicForce>(p);
}

namespace {

std::unique_ptr<Element> build(const DeclaredParams& p) {
  HarmonicForceParams s;
  s.dof = p.dof("dof");
  s.amplitude = p.number("amplitude");
  s.order = p.number("order");
  s.phase = p.number("phase");
  s.where = p.where();
  return make_harmonic_force(s);
}

}  // namespace

const ElementDeclaration& harmonic_force_declaration() {
  static const ElementDeclaration d{
      .table = {.name = "harmonic_force",
                .summary = "load amplitude cos(order theta + phase) on one DOF",
                .header = "harmonic_force.hpp",
                .keys = {{.name = "dof", .kind = KeyKind::dof, .meaning = "the loaded DOF"},
                         {.name = "amplitude",
                          .kind = KeyKind::number,
                          .unit = "N",
                          .range = decl::finite(),
                          .meaning = "force amplitude"},
                         {.name = "order",
                          .kind = KeyKind::number,
                          .fallback = decl::value(1.0),
                          .range = decl::finite(),
                          .meaning = "multiple of the rotor angle theta"},
                         {.name = "phase",
                          .kind = KeyKind::number,
                          .fallback = decl::value(0.0),
                          .unit = "rad",
                          .range = decl::finite(),
                          .meaning = "phase at theta = 0"}},
                .examples = {"dof = \"disk.x\"\namplitude = 10.0",
                             "dof = \"disk.y\"\namplitude = 10.0\norder = 2\nphase = 1.5708"}},
      .build = build};
  return d;
}

}  // namespace rub
