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

// Whether `name` (a modulus partition: all, blade, blade<k>, rotor, casing,
// other) selects DOF d; nullopt when the name is not a partition.
std::optional<bool> selects(const std::string& name, const DofInfo& d) {
  if (name == "all") return true;
  if (name == "blade") return d.partition == Partition::blade;
  int blade = -1;
  const auto p = parse_partition(name, &blade);
  if (!p || name.empty()) return std::nullopt;
  if (*p == Partition::blade) return d.partition == Partition::blade && d.blade == blade;
  return d.partition == *p;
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
    scaled_.assign(static_cast<size_t>(n), 0);
    if (!w.empty()) {
      std::string names;
      for (const std::string& name : speed_->modulus_partitions) {
        names += (names.empty() ? "" : ", ") + name;
        for (Index i = 0; i < n; ++i) {
          const auto hit = selects(name, dofs_[i]);
          if (!hit)
            throw InputError(source_ + ": modulus partition '" + name +
                             "': expected all, blade, blade<k>, rotor, casing or other");
          if (*hit) scaled_[static_cast<size_t>(i)] = 1;
        }
      }
      for (char c : scaled_) modulus_dofs_ += c;
      if (modulus_dofs_ == 0)
        throw InputError(source_ + ": the modulus factor scales the partitions [" + names +
                         "] but no DOF of the model is in them (partitions come from the DOF "
                         "map); name the partitions to scale, or \"all\" for the whole model");
    }
    k0_parts_ = split(stiffness_);
    dk_parts_ = split(SparseMatrix(speed_->k1 - stiffness_));
    modulus_coupled_ = k0_parts_[1].nonZeros() > 0 || dk_parts_[1].nonZeros() > 0;
  }
}

std::array<SparseMatrix, 3> LinearModel::split(const SparseMatrix& a) const {
  std::array<std::vector<Eigen::Triplet<double>>, 3> t;
  for (Index k = 0; k < a.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(a, k); it; ++it) {
      if (it.value() == 0.0) continue;
      const int part = scaled_[static_cast<size_t>(it.row())] + scaled_[static_cast<size_t>(it.col())];
      t[static_cast<size_t>(part)].emplace_back(it.row(), it.col(), it.value());
    }
  std::array<SparseMatrix, 3> out;
  for (size_t p = 0; p < 3; ++p) {
    out[p].resize(a.rows(), a.cols());
    out[p].setFromTriplets(t[p].begin(), t[p].end());
    out[p].makeCompressed();
  }
  return out;
}

bool LinearModel::modulus_scales(Index i) const {
  return !scaled_.empty() && modulus_dofs_ > 0 && scaled_[static_cast<size_t>(i)] != 0;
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
  const double f = modulus_factor(omega);
  const double c[3] = {1.0, std::sqrt(f), f};
  SparseMatrix k(size(), size());
  for (size_t p = 0; p < 3; ++p) {
    if (k0_parts_[p].nonZeros() > 0) k += c[p] * k0_parts_[p];
    if (dk_parts_[p].nonZeros() > 0 && s != 0.0) k += (c[p] * s) * dk_parts_[p];
  }
  k.makeCompressed();
  return k;
}

void LinearModel::add_stiffness_product(double omega, const Eigen::Ref<const Eigen::VectorXd>& q,
                                        Eigen::Ref<Eigen::VectorXd> out) const {
  if (!speed_) {
    out.noalias() += stiffness_ * q;
    return;
  }
  const double s = square_law_weight(omega);
  const double f = modulus_factor(omega);
  const double c[3] = {1.0, std::sqrt(f), f};
  for (size_t p = 0; p < 3; ++p) {
    if (k0_parts_[p].nonZeros() > 0) out.noalias() += c[p] * (k0_parts_[p] * q);
    if (dk_parts_[p].nonZeros() > 0 && s != 0.0) out.noalias() += (c[p] * s) * (dk_parts_[p] * q);
  }
}

}  // namespace rub
