// The textbook elements: cubic spring, gap spring, dashpot, harmonic force
// (see textbook.hpp for the laws and sign convention).

#include "rub/elements/textbook.hpp"

#include <cmath>

#include "element_support.hpp"

namespace rub {
namespace {

// An element on one DOF against ground or on a pair (a, b), whose force on a is
// a scalar law of the relative displacement u = q_a - q_b and velocity
// w = v_a - v_b, and whose force on b is the reaction.
class PairElement : public Element {
 public:
  PairElement(Index a, Index b, const std::string& where, const std::string& type)
      : dofs_{a, b}, n_(b == kGround ? 1 : 2), describe_(detail::describe_element(where, type)) {
    if (a < 0) detail::bad_param(where, type, "dof", static_cast<double>(a), "must be a model row");
    if (b != kGround && (b < 0 || b == a))
      detail::bad_param(where, type, "dof_b", static_cast<double>(b),
                        "must be ground or a row other than dof_a");
  }

  std::span<const Index> dofs() const override { return {dofs_.data(), n_}; }
  std::string describe() const override { return describe_; }

  Status evaluate(const Step&, ConstVec q, ConstVec v, const History*, Vec force, Mat* dfdq,
                  Mat* dfdv, History*) const override {
    const double u = n_ == 2 ? q[0] - q[1] : q[0];
    const double w = n_ == 2 ? v[0] - v[1] : v[0];
    double dfdu = 0.0, dfdw = 0.0;
    const double f = law(u, w, &dfdu, &dfdw);
    force[0] = f;
    if (n_ == 2) force[1] = -f;
    // d f_a / d q_a = dfdu, d f_a / d q_b = -dfdu; f_b = -f_a.
    auto fill = [this](Mat* jac, double d) {
      if (!jac) return;
      (*jac)(0, 0) = d;
      if (n_ == 2) {
        (*jac)(0, 1) = -d;
        (*jac)(1, 0) = -d;
        (*jac)(1, 1) = d;
      }
    };
    fill(dfdq, dfdu);
    fill(dfdv, dfdw);
    return std::isfinite(f) ? Status::ok : Status::retry;
  }

 protected:
  // Force on dof a and its derivatives with respect to u and w.
  virtual double law(double u, double w, double* dfdu, double* dfdw) const = 0;
  Index a() const { return dofs_[0]; }
  Index b() const { return dofs_[1]; }
  bool grounded() const { return n_ == 1; }

 private:
  std::array<Index, 2> dofs_;
  size_t n_;
  std::string describe_;
};

}  // namespace

class CubicSpring final : public PairElement {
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

class GapSpring final : public PairElement {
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

class Dashpot final : public PairElement {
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

class HarmonicForce final : public Element {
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
    return t;
  }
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

std::unique_ptr<Element> make_cubic_spring(const CubicSpringParams& p) {
  return std::make_unique<CubicSpring>(p);
}
std::unique_ptr<Element> make_gap_spring(const GapSpringParams& p) {
  return std::make_unique<GapSpring>(p);
}
std::unique_ptr<Element> make_dashpot(const DashpotParams& p) {
  return std::make_unique<Dashpot>(p);
}
std::unique_ptr<Element> make_harmonic_force(const HarmonicForceParams& p) {
  return std::make_unique<HarmonicForce>(p);
}

}  // namespace rub
