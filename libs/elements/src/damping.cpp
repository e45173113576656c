// Rayleigh and modal damping as linear elements (see damping.hpp).

#include "rub/elements/damping.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "element_support.hpp"
#include "rub/elements/element_declaration.hpp"

namespace rub {

LinearDamping::LinearDamping(const SparseMatrix& c, std::string description)
    : global_(c), description_(std::move(description)) {
  RUB_DEMAND(c.rows() == c.cols(), "damping matrix must be square");
  global_.prune(0.0);
  global_.makeCompressed();
  const Index n = global_.rows();
  std::vector<Index> local_of(static_cast<size_t>(n), -1);
  for (Index k = 0; k < global_.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(global_, k); it; ++it) {
      local_of[static_cast<size_t>(it.row())] = 0;
      local_of[static_cast<size_t>(it.col())] = 0;
    }
  for (Index i = 0; i < n; ++i)
    if (local_of[static_cast<size_t>(i)] == 0) {
      local_of[static_cast<size_t>(i)] = static_cast<Index>(dofs_.size());
      dofs_.push_back(i);
    }
  std::vector<Triplet> t;
  for (Index k = 0; k < global_.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(global_, k); it; ++it)
      t.emplace_back(local_of[static_cast<size_t>(it.row())],
                     local_of[static_cast<size_t>(it.col())], it.value());
  const Index m = static_cast<Index>(dofs_.size());
  local_.resize(m, m);
  local_.setFromTriplets(t.begin(), t.end());
  local_.makeCompressed();
}

Traits LinearDamping::traits() const {
  Traits t;
  t.linear = true;
  t.uses_velocity = true;
  return t;
}

Status LinearDamping::evaluate(const Step&, ConstVec, ConstVec v, const History*, Vec force,
                               Mat* dfdq, Mat* dfdv, History*) const {
  force.setZero();
  for (Index k = 0; k < local_.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(local_, k); it; ++it)
      force[it.row()] -= it.value() * v[it.col()];
  if (dfdq) dfdq->setZero();
  if (dfdv) {
    dfdv->setZero();
    for (Index k = 0; k < local_.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(local_, k); it; ++it)
        (*dfdv)(it.row(), it.col()) = -it.value();
  }
  return detail::finite_or_retry(force);
}

bool LinearDamping::linear_matrices(double, std::vector<Triplet>* damping,
                                    std::vector<Triplet>*) const {
  if (damping)
    for (Index k = 0; k < global_.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(global_, k); it; ++it)
        damping->emplace_back(it.row(), it.col(), it.value());
  return true;
}

SparseMatrix rayleigh_matrix(const RayleighParams& p, const SparseMatrix& m, const SparseMatrix& k) {
  return p.alpha * m + p.beta * k;
}

SparseMatrix modal_matrix(const ModalDampingParams& p, const SparseMatrix& m_sparse,
                          const SparseMatrix& k_sparse) {
  const std::string where = p.where.empty() ? "[damping]" : p.where;
  const Index n = m_sparse.rows();
  const Eigen::MatrixXd m = Eigen::MatrixXd(m_sparse);
  const Eigen::MatrixXd k = Eigen::MatrixXd(k_sparse);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(k, m);
  if (eig.info() != Eigen::Success)
    throw InputError(where + " modal: the eigenproblem of the model failed");
  // Eigen normalises the eigenvectors so that Phi^T M Phi = I; ascending eigenvalues.
  const Eigen::MatrixXd& phi = eig.eigenvectors();
  Eigen::VectorXd d(n);
  for (Index i = 0; i < n; ++i) {
    const double w = std::sqrt(std::max(0.0, eig.eigenvalues()[i]));
    const double zeta = p.ratios.size() == 1
                            ? p.ratios[0]
                            : (static_cast<size_t>(i) < p.ratios.size() ? p.ratios[static_cast<size_t>(i)] : 0.0);
    d[i] = 2.0 * zeta * w;
  }
  const Eigen::MatrixXd mphi = m * phi;
  Eigen::MatrixXd c = mphi * d.asDiagonal() * mphi.transpose();
  c = 0.5 * (c + c.transpose()).eval();
  const double largest = c.cwiseAbs().maxCoeff();
  return c.sparseView(1.0, 1e-14 * largest);
}

SpeedDamping::SpeedDamping(const LinearModel& model, std::optional<RayleighParams> rayleigh,
                           std::optional<ModalDampingParams> modal, std::string description)
    : model_(model),
      rayleigh_(std::move(rayleigh)),
      modal_(std::move(modal)),
      description_(std::move(description)) {
  RUB_DEMAND(rayleigh_.has_value() != modal_.has_value(), "one kind of damping per element");
  for (Index i = 0; i < model.size(); ++i) dofs_.push_back(i);
}

Traits SpeedDamping::traits() const {
  Traits t;
  t.linear = true;
  t.uses_velocity = true;
  t.speed = SpeedDependence::refreshed;
  return t;
}

SparseMatrix SpeedDamping::matrix_at(double omega) const {
  const SparseMatrix k = model_.stiffness_at(omega);
  return rayleigh_ ? rayleigh_matrix(*rayleigh_, model_.mass(), k)
                   : modal_matrix(*modal_, model_.mass(), k);
}

Status SpeedDamping::evaluate(const Step& step, ConstVec, ConstVec v, const History*, Vec force,
                              Mat* dfdq, Mat* dfdv, History*) const {
  const SparseMatrix c = matrix_at(step.to.omega);  // dofs() are every row, in order
  force.noalias() = -(c * v);
  if (dfdq) dfdq->setZero();
  if (dfdv) *dfdv = -Eigen::MatrixXd(c);
  return detail::finite_or_retry(force);
}

bool SpeedDamping::linear_matrices(double omega, std::vector<Triplet>* damping,
                                   std::vector<Triplet>*) const {
  if (!damping) return true;
  const SparseMatrix c = matrix_at(omega);
  for (Index k = 0; k < c.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(c, k); it; ++it)
      damping->emplace_back(it.row(), it.col(), it.value());
  return true;
}

namespace {

// ", from K(W)" when the damping follows the speed, "" otherwise.
std::string follows(bool current) { return current ? ", from K(W)" : ""; }

}  // namespace

std::unique_ptr<Element> make_rayleigh_damping(const RayleighParams& p, const LinearModel& model) {
  const std::string where = p.where.empty() ? "[damping]" : p.where;
  detail::require_non_negative(where, "rayleigh", "rayleigh.alpha", p.alpha);
  detail::require_non_negative(where, "rayleigh", "rayleigh.beta", p.beta);
  const bool current = p.current && model.speed_dependent();
  std::string what = "Rayleigh damping (alpha = " + detail::format_number(p.alpha) +
                     ", beta = " + detail::format_number(p.beta) + follows(current) + ")";
  if (current) return std::make_unique<SpeedDamping>(model, p, std::nullopt, std::move(what));
  return std::make_unique<LinearDamping>(rayleigh_matrix(p, model.mass(), model.stiffness()),
                                         std::move(what));
}

std::unique_ptr<Element> make_modal_damping(const ModalDampingParams& p, const LinearModel& model) {
  const std::string where = p.where.empty() ? "[damping]" : p.where;
  if (p.ratios.empty()) throw InputError(where + " modal: give a ratio or a list of ratios");
  for (double z : p.ratios) detail::require_non_negative(where, "modal", "modal", z);
  const Index n = model.size();
  if (n > kModalDenseLimit)
    throw InputError(where + " modal: the model has " + std::to_string(n) +
                     " DOFs; modal damping is dense and limited to " +
                     std::to_string(kModalDenseLimit) + " (use rayleigh)");
  const bool current = p.current && model.speed_dependent();
  std::string what = "modal damping (";
  what += p.ratios.size() == 1 ? "ratio " + detail::format_number(p.ratios[0])
                               : std::to_string(p.ratios.size()) + " ratios";
  what += follows(current) + ")";
  if (current) {
    auto d = std::make_unique<SpeedDamping>(model, std::nullopt, p, std::move(what));
    d->matrix_at(model.speed_stiffness()->omega0);  // an eigenproblem that fails does so now
    return d;
  }
  return std::make_unique<LinearDamping>(modal_matrix(p, model.mass(), model.stiffness()),
                                         std::move(what));
}

namespace {

const TableDeclaration& rayleigh_declaration() {
  static const TableDeclaration d{
      .name = "rayleigh",
      .summary = "Rayleigh damping C = alpha M + beta K (K0 or K(W): [damping] stiffness)",
      .header = "damping.hpp",
      .keys = {{.name = "alpha",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "1/s",
                .range = decl::non_negative(),
                .meaning = "mass-proportional coefficient"},
               {.name = "beta",
                .kind = KeyKind::number,
                .fallback = decl::value(0.0),
                .unit = "s",
                .range = decl::non_negative(),
                .meaning = "stiffness-proportional coefficient (K: see [damping] stiffness)"}}};
  return d;
}

}  // namespace

const TableDeclaration& damping_declaration() {
  static const TableDeclaration d{
      .name = "[damping]",
      .summary = "linear damping of the model, as elements f = -C v",
      .header = "damping.hpp",
      .keys = {{.name = "rayleigh",
                .kind = KeyKind::table,
                .fallback = decl::absent("none"),
                .meaning = "{ alpha, beta }: C = alpha M + beta K (K0 or K(W): stiffness)",
                .items = &rayleigh_declaration()},
               {.name = "modal",
                .kind = KeyKind::number_or_numbers,
                .fallback = decl::absent("none"),
                .range = decl::non_negative(),
                .constraint = "dense: models up to " + std::to_string(kModalDenseLimit) + " DOFs",
                .meaning = "damping ratio of every mode, or ratios of the lowest modes in order"},
               {.name = "stiffness",
                .kind = KeyKind::string,
                .fallback = decl::value("rest"),
                .choices = {"rest", "current"},
                .meaning = "the K that beta K and the modes are built from: rest = K0 (the "
                           "model's stiffness at omega0) at every speed; current = K(W) at the "
                           "solver's speed (each rubhb point; rubtm: each refresh of its "
                           "factorised matrices, [timedomain] omega_refresh), so the ratios "
                           "hold at every speed of a two-speed model"}},
      .rules = {"rayleigh and modal may be given together (their C add)",
                "stiffness applies to both; on a model with one stiffness both values are the "
                "same"},
      .examples = {"rayleigh = { alpha = 2.0, beta = 2.0e-5 }", "modal = [0.01, 0.02, 0.02]",
                   "modal = 0.01", "modal = 0.02\nstiffness = \"current\""}};
  return d;
}

std::vector<std::unique_ptr<Element>> make_damping(const Params& damping_table,
                                                   const LinearModel& model) {
  const DeclaredParams damping(damping_table, damping_declaration(), &model);
  std::vector<std::unique_ptr<Element>> out;
  const bool current = damping.string("stiffness") == "current";
  if (damping.has("rayleigh")) {
    const DeclaredParams r = damping.table("rayleigh");
    RayleighParams s;
    s.alpha = r.number("alpha");
    s.beta = r.number("beta");
    s.where = damping.where();
    s.current = current;
    out.push_back(make_rayleigh_damping(s, model));
  }
  if (damping.has("modal")) {
    ModalDampingParams s;
    s.ratios = damping.numbers("modal");
    if (s.ratios.empty()) throw damping.error("modal", "needs at least one ratio");
    if (model.size() > kModalDenseLimit)
      throw damping.error("modal", "modal damping is dense and limited to " +
                                       std::to_string(kModalDenseLimit) +
                                       " DOFs; use rayleigh for this model");
    s.where = damping.where();
    s.current = current;
    out.push_back(make_modal_damping(s, model));
  }
  return out;
}

}  // namespace rub
