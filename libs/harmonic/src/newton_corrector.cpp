// The structured dogleg Newton corrector (corrector = newton, the default): the
// HB residual and its structured Jacobian (jacobian.hpp) at fixed speed, or
// bordered by the arclength row, minimised by the dogleg of dogleg.hpp.

#include "corrector_backends.hpp"
#include "dogleg.hpp"
#include "rub/harmonic/jacobian.hpp"

namespace rub::detail {
namespace {

// Trials over which |r| must halve on a continuation step (dogleg.hpp).
constexpr int kStallWindow = 10;

// r(x) at fixed omega.
class PointProblem final : public DoglegProblem {
 public:
  PointProblem(HarmonicSystem& system, double omega, const HarmonicOptions& options)
      : system_(system), omega_(omega), options_(options) {}

  bool evaluate(const Eigen::VectorXd& z, Eigen::VectorXd* r, bool jacobian) override {
    r->resize(z.size());
    return system_.evaluate_structured(z, omega_, *r, jacobian ? &jac_ : nullptr, nullptr);
  }
  bool newton_step(const Eigen::VectorXd& r, Eigen::VectorXd* d) override {
    if (!jac_.factorize()) return false;
    d->resize(r.size());
    jac_.solve(-r, *d);
    return true;
  }
  void apply(const Eigen::VectorXd& v, Eigen::VectorXd* jv) const override {
    jv->resize(v.size());
    jac_.apply(v, *jv);
  }
  void apply_transpose(const Eigen::VectorXd& v, Eigen::VectorXd* jtv) const override {
    jtv->resize(v.size());
    jac_.apply_transpose(v, *jtv);
  }
  bool converged(const Eigen::VectorXd&, const Eigen::VectorXd& r) const override {
    // A decade below the tolerance, as a root found by Newton costs one more step.
    return is_root(r.norm(), system_.residual_scale(), 0.1 * options_.tolerance, options_);
  }
  std::string failure() const override { return system_.message(); }

 private:
  HarmonicSystem& system_;
  double omega_;
  const HarmonicOptions& options_;
  HbJacobian jac_;
};

// (r(x, omega); weight * tangent . (z - z_pred)) in p = (x, omega), with the
// Jacobian [[J, dr/domega], [weight kappa t_x^T, weight t_omega]].
class ArclengthProblem final : public DoglegProblem {
 public:
  ArclengthProblem(HarmonicSystem& system, const Eigen::VectorXd& tangent,
                   const Eigen::VectorXd& z_pred, double kappa, double weight, double zsize,
                   double step, const HarmonicOptions& options)
      : system_(system),
        tangent_(tangent),
        z_pred_(z_pred),
        kappa_(kappa),
        weight_(weight),
        zsize_(zsize),
        step_(step),
        options_(options),
        dim_(system.unknowns()),
        row_(weight * kappa * tangent.head(dim_)),
        corner_(weight * tangent[dim_]),
        dw_(dim_) {}

  bool evaluate(const Eigen::VectorXd& p, Eigen::VectorXd* r, bool jacobian) override {
    const double omega = p[dim_];
    r->resize(dim_ + 1);
    Eigen::Ref<Eigen::VectorXd> dw(dw_);
    // Keep the W-derivatives with every update so that the Jacobian at an accepted
    // trial point reuses the same factorisations.
    if (!system_.prepare(omega, true)) return false;
    if (!system_.evaluate_structured(p.head(dim_), omega, r->head(dim_),
                                     jacobian ? &jac_ : nullptr, jacobian ? &dw : nullptr))
      return false;
    g_ = arclength_equation(p, tangent_, z_pred_, kappa_);
    (*r)[dim_] = weight_ * g_;
    return true;
  }
  bool newton_step(const Eigen::VectorXd& r, Eigen::VectorXd* d) override {
    if (!jac_.factorize(&dw_, &row_, corner_)) return false;
    d->resize(dim_ + 1);
    double w = 0.0;
    jac_.solve(-r.head(dim_), d->head(dim_), -r[dim_], &w);
    (*d)[dim_] = w;
    return true;
  }
  void apply(const Eigen::VectorXd& v, Eigen::VectorXd* jv) const override {
    jv->resize(dim_ + 1);
    jac_.apply(v.head(dim_), jv->head(dim_));
    jv->head(dim_) += v[dim_] * dw_;
    (*jv)[dim_] = row_.dot(v.head(dim_)) + corner_ * v[dim_];
  }
  void apply_transpose(const Eigen::VectorXd& v, Eigen::VectorXd* jtv) const override {
    jtv->resize(dim_ + 1);
    jac_.apply_transpose(v.head(dim_), jtv->head(dim_));
    jtv->head(dim_) += v[dim_] * row_;
    (*jtv)[dim_] = dw_.dot(v.head(dim_)) + corner_ * v[dim_];
  }
  bool converged(const Eigen::VectorXd&, const Eigen::VectorXd& r) const override {
    return is_root(r.head(dim_).norm(), system_.residual_scale(), 0.1 * options_.tolerance,
                   options_) &&
           on_plane(g_, zsize_, step_, options_);
  }
  std::string failure() const override { return system_.message(); }

 private:
  HarmonicSystem& system_;
  const Eigen::VectorXd& tangent_;
  const Eigen::VectorXd& z_pred_;
  double kappa_, weight_, zsize_, step_;
  const HarmonicOptions& options_;
  Index dim_;
  Eigen::VectorXd row_;  // weight kappa t_x
  double corner_;        // weight t_omega
  Eigen::VectorXd dw_;   // dr/domega at the last Jacobian
  double g_ = 0.0;       // the arclength equation at the last evaluation
  HbJacobian jac_;
};

CorrectorResult result_of(const DoglegResult& d) {
  CorrectorResult out;
  out.iterations = d.iterations;
  out.message = d.message;
  return out;
}

}  // namespace

CorrectorResult newton_point(HarmonicSystem& system, double omega, Eigen::VectorXd* x,
                             const HarmonicOptions& options) {
  PointProblem problem(system, omega, options);
  return result_of(dogleg(problem, x, options.max_iterations));
}

CorrectorResult newton_arclength(HarmonicSystem& system, Eigen::VectorXd* p,
                                 const Eigen::VectorXd& tangent, const Eigen::VectorXd& z_pred,
                                 double kappa, double weight, double zsize, double step,
                                 const HarmonicOptions& options) {
  ArclengthProblem problem(system, tangent, z_pred, kappa, weight, zsize, step, options);
  // A continuation step whose corrector stalls is retried with half the step
  // (continuation.cpp) rather than run to max_iterations.
  return result_of(dogleg(problem, p, options.max_iterations, kStallWindow));
}

}  // namespace rub::detail
