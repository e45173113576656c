#include "rub/elements/gyroscopic.hpp"

#include "element_support.hpp"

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
  t.uses_velocity = true;
  return t;
}

Status Gyroscopic::evaluate(const Step& step, ConstVec, ConstVec v, const History*, Vec force,
                            Mat* dfdq, Mat* dfdv, History*) const {
  const double g = ip_ * step.to.omega;
  force[0] = -g * v[1];
  force[1] = g * v[0];
  if (dfdq) dfdq->setZero();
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

}  // namespace rub
