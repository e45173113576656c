#pragma once
// Modal analysis of a LinearModel: the generalised symmetric eigenproblem
// K phi = w^2 M phi for the lowest modes. Dense (Eigen's generalised
// self-adjoint solver) for small models, Spectra shift-invert for large sparse
// ones, chosen by size.

#include <Eigen/Dense>

#include "rub/model/linear_model.hpp"

namespace rub {

struct ModalOptions {
  int modes = 0;              // how many lowest modes; 0: all (dense only)
  Index dense_limit = 2000;   // models up to this size use the dense solver
  double shift = 0.0;         // shift-invert sigma (rad/s)^2 for the sparse solver
  void validate() const;
};

struct Modes {
  Eigen::VectorXd omega;         // natural frequencies, rad/s, ascending
  Eigen::VectorXd frequency_hz;  // omega / 2 pi
  Eigen::MatrixXd shapes;        // columns: mode shapes, mass-normalised (phi^T M phi = 1)
  Eigen::VectorXd modal_mass;    // of the shapes as normalised to a unit largest entry
  bool used_sparse = false;
};

Modes modal_analysis(const SparseMatrix& mass, const SparseMatrix& stiffness,
                     const ModalOptions& options = {});
inline Modes modal_analysis(const LinearModel& model, const ModalOptions& options = {}) {
  return modal_analysis(model.mass(), model.stiffness(), options);
}

}  // namespace rub
