#pragma once
// Modal analysis of a LinearModel: the generalised symmetric eigenproblem
// K phi = w^2 M phi for the lowest modes. Dense (Eigen's generalised
// self-adjoint solver) for small models, Spectra shift-invert for large sparse
// ones, chosen by size.

#include <Eigen/Dense>
#include <string>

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

// The rotor speed (rad/s) at which engine order `order` meets mode `mode` of the
// model: the Campbell-diagram crossing Omega = w_k(K(Omega)) / order, with w_k the
// k-th natural frequency (1-based, ascending, rigid-body modes included) of the
// undamped model without its elements (no gyroscopics). For a speed-dependent
// model it is found by fixed-point iteration (relative 1e-12); otherwise one modal
// analysis. Throws InputError naming `where` when the model has fewer modes, the
// mode is a rigid-body mode (w_k = 0) or the iteration does not converge in 100 steps.
// *frequency_hz, when given, receives w_k / (2 pi) at the crossing.
double mode_crossing_speed(const LinearModel& model, int mode, double order,
                           const std::string& where, double* frequency_hz = nullptr);

}  // namespace rub
