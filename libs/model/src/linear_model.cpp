#include "rub/model/linear_model.hpp"

#include <algorithm>
#include <cmath>

#include "rub/model/error.hpp"

namespace rub {
namespace {

void check_matrix(const SparseMatrix& a, const std::string& what, const std::string& source,
                  Index n) {
  if (a.rows() != a.cols())
    throw InputError(source + ": " + what + " is " + std::to_string(a.rows()) + " x " +
                     std::to_string(a.cols()) + ": must be square");
  if (a.rows() != n)
    throw InputError(source + ": " + what + " is " + std::to_string(a.rows()) + " x " +
                     std::to_string(a.cols()) + " but the model has " + std::to_string(n) +
                     " DOFs");
  double largest = 0.0;
  for (Index k = 0; k < a.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(a, k); it; ++it) {
      if (!std::isfinite(it.value()))
        throw InputError(source + ": " + what + " entry (" + std::to_string(it.row() + 1) + ", " +
                         std::to_string(it.col() + 1) + ") is not finite");
      largest = std::max(largest, std::abs(it.value()));
    }
  const SparseMatrix diff = SparseMatrix(a.transpose()) - a;
  for (Index k = 0; k < diff.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(diff, k); it; ++it)
      if (std::abs(it.value()) > 1e-9 * largest)
        throw InputError(source + ": " + what + " is not symmetric: entries (" +
                         std::to_string(it.row() + 1) + ", " + std::to_string(it.col() + 1) +
                         ") and (" + std::to_string(it.col() + 1) + ", " +
                         std::to_string(it.row() + 1) + ") differ");
}

}  // namespace

LinearModel::LinearModel(SparseMatrix mass, SparseMatrix stiffness, DofMap dofs,
                         std::optional<SpeedStiffness> speed, std::string source)
    : mass_(std::move(mass)),
      stiffness_(std::move(stiffness)),
      dofs_(std::move(dofs)),
      speed_(std::move(speed)),
      source_(std::move(source)) {
  const Index n = dofs_.size();
  if (n == 0) throw InputError(source_ + ": the model has no DOFs");
  mass_.makeCompressed();
  stiffness_.makeCompressed();
  check_matrix(mass_, "mass", source_, n);
  check_matrix(stiffness_, "stiffness", source_, n);
  for (Index i = 0; i < n; ++i)
    if (!(mass_.coeff(i, i) > 0.0))
      throw InputError(source_ + ": mass diagonal entry " + std::to_string(i + 1) + " (" +
                       dofs_.label(i) + ") = " + std::to_string(mass_.coeff(i, i)) +
                       ": must be > 0");
  if (speed_) {
    speed_->k1.makeCompressed();
    check_matrix(speed_->k1, "second-speed stiffness", source_, n);
    if (!(std::isfinite(speed_->omega0) && std::isfinite(speed_->omega1)) ||
        speed_->omega0 * speed_->omega0 == speed_->omega1 * speed_->omega1)
      throw InputError(source_ + ": the two stiffness speeds must differ");
    const auto& w = speed_->modulus_omega;
    const auto& f = speed_->modulus_factor;
    if (w.size() != f.size())
      throw InputError(source_ + ": modulus table speeds and factors differ in length");
    for (size_t i = 0; i < w.size(); ++i) {
      if (!(f[i] > 0.0) || !std::isfinite(f[i]))
        throw InputError(source_ + ": modulus factor " + std::to_string(i + 1) + " must be > 0");
      if (i > 0 && !(w[i] > w[i - 1]))
        throw InputError(source_ + ": modulus table speeds must increase");
    }
  }
}

double LinearModel::square_law_weight(double omega) const {
  if (!speed_) return 0.0;
  const double w0 = speed_->omega0 * speed_->omega0;
  const double w1 = speed_->omega1 * speed_->omega1;
  return (omega * omega - w0) / (w1 - w0);
}

double LinearModel::modulus_factor(double omega) const {
  if (!speed_ || speed_->modulus_omega.empty()) return 1.0;
  const auto& w = speed_->modulus_omega;
  const auto& f = speed_->modulus_factor;
  if (omega <= w.front()) return f.front();
  if (omega >= w.back()) return f.back();
  const auto hi = static_cast<size_t>(std::upper_bound(w.begin(), w.end(), omega) - w.begin());
  const size_t lo = hi - 1;
  const double s = (omega - w[lo]) / (w[hi] - w[lo]);
  return (1.0 - s) * f[lo] + s * f[hi];
}

SparseMatrix LinearModel::stiffness_at(double omega) const {
  if (!speed_) return stiffness_;
  const double s = square_law_weight(omega);
  SparseMatrix k = (1.0 - s) * stiffness_ + s * speed_->k1;
  return modulus_factor(omega) * k;
}

}  // namespace rub
