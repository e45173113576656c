// Element classification and the assembly of C(W), K(W) (see linear_structure.hpp).

#include "rub/structure/linear_structure.hpp"

#include <algorithm>
#include <cmath>

#include "rub/model/error.hpp"

namespace rub {
namespace {

// Speeds at which every element declared speed independent is checked at
// construction (rad/s; debug builds check every speed asked for as well).
constexpr double kCheckSpeeds[] = {377.0, 1234.5};

Index extent(const std::vector<Triplet>& t) {
  Index n = 0;
  for (const Triplet& x : t) n = std::max({n, Index{x.row() + 1}, Index{x.col() + 1}});
  return n;
}

double max_abs(const SparseMatrix& a) {
  double m = 0.0;
  for (Index k = 0; k < a.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(a, k); it; ++it) m = std::max(m, std::abs(it.value()));
  return m;
}

bool nearly_equal(const std::vector<Triplet>& a, const std::vector<Triplet>& b) {
  const Index n = std::max(extent(a), extent(b));
  const SparseMatrix ma = sparse_from_triplets(n, a), mb = sparse_from_triplets(n, b);
  const double scale = std::max(max_abs(ma), max_abs(mb));
  return max_abs(SparseMatrix(ma - mb)) <= 1e-13 * scale;
}

// Stops the program (an internal error: an element's code is wrong) on a mismatch.
void demand_declared(const std::string& mismatch) {
  if (!mismatch.empty())
    demand_failed("the element's declared speed dependence", __FILE__, __LINE__, mismatch);
}

bool has(std::initializer_list<ElementRole> roles, ElementRole r) {
  return std::find(roles.begin(), roles.end(), r) != roles.end();
}

}  // namespace

const char* role_name(ElementRole role) {
  switch (role) {
    case ElementRole::folded: return "folded";
    case ElementRole::speed_linear: return "speed_linear";
    case ElementRole::refreshed: return "refreshed";
    case ElementRole::load: return "load";
    case ElementRole::nonlinear: return "nonlinear";
  }
  return "?";
}

SparseMatrix sparse_from_triplets(Index n, const std::vector<Triplet>& triplets) {
  SparseMatrix m(n, n);
  m.setFromTriplets(triplets.begin(), triplets.end());
  return m;
}

bool element_is_speed_dependent(const Element& e) {
  return e.traits().speed != SpeedDependence::none;
}

std::string speed_declaration_mismatch(const Element& e, double omega) {
  const Traits t = e.traits();
  if (!t.linear || t.has_history || t.state_independent || t.speed != SpeedDependence::none)
    return {};
  std::vector<Triplet> c0, k0, c, k;
  if (!e.linear_matrices(0.0, &c0, &k0) || !e.linear_matrices(omega, &c, &k)) return {};
  if (nearly_equal(c0, c) && nearly_equal(k0, k)) return {};
  return e.describe() + " declares its linear matrices independent of the speed (Traits::speed = "
         "none), but they differ at " + std::to_string(omega) + " rad/s from those at 0: "
         "declare SpeedDependence::exact or ::refreshed";
}

ElementRole classify_element(const Element& e) {
  const Traits t = e.traits();
  if (t.state_independent) return ElementRole::load;
  if (!t.linear || t.has_history) return ElementRole::nonlinear;
  std::vector<Triplet> c, k;
  if (!e.linear_matrices(0.0, &c, &k)) return ElementRole::nonlinear;
  switch (t.speed) {
    case SpeedDependence::none: return ElementRole::folded;
    case SpeedDependence::exact: return ElementRole::speed_linear;
    case SpeedDependence::refreshed: return ElementRole::refreshed;
  }
  return ElementRole::nonlinear;
}

LinearStructure::LinearStructure(const LinearModel& model, std::vector<const Element*> elements)
    : model_(model), elements_(std::move(elements)) {
  const Index n = model_.size();
  std::vector<Triplet> c, k;
  for (const Element* e : elements_) {
    RUB_DEMAND(e != nullptr);
    for (Index d : e->dofs())
      if (d < 0 || d >= n)
        throw InputError(e->describe() + ": dof row " + std::to_string(d) +
                         " is not in the model (" + std::to_string(n) + " rows)");
    const ElementRole r = classify_element(*e);
    roles_.push_back(r);
    if (r == ElementRole::folded) {
      e->linear_matrices(0.0, &c, &k);
      for (double omega : kCheckSpeeds) {
        demand_declared(speed_declaration_mismatch(*e, omega));
      }
    }
    if (r == ElementRole::speed_linear || r == ElementRole::refreshed) speed_dependent_ = true;
    if (r == ElementRole::refreshed) has_refreshed_ = true;
  }
  for (const std::vector<Triplet>* t : {&c, &k})
    for (const Triplet& x : *t)
      RUB_DEMAND(x.row() >= 0 && x.row() < n && x.col() >= 0 && x.col() < n,
                 "an element's linear matrices reach outside the model");
  c_folded_ = sparse_from_triplets(n, c);
  k_folded_ = sparse_from_triplets(n, k);
  speed_dependent_ = speed_dependent_ || model_.speed_dependent();
}

std::vector<const Element*> LinearStructure::elements_with(
    std::initializer_list<ElementRole> roles) const {
  std::vector<const Element*> out;
  for (size_t i = 0; i < elements_.size(); ++i)
    if (has(roles, roles_[i])) out.push_back(elements_[i]);
  return out;
}

std::vector<Index> LinearStructure::dofs_of(std::initializer_list<ElementRole> roles) const {
  std::vector<Index> out;
  for (size_t i = 0; i < elements_.size(); ++i)
    if (has(roles, roles_[i]))
      for (Index d : elements_[i]->dofs()) out.push_back(d);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void LinearStructure::append(ElementRole role, double omega, std::vector<Triplet>* damping,
                             std::vector<Triplet>* stiffness) const {
  for (size_t i = 0; i < elements_.size(); ++i)
    if (roles_[i] == role) elements_[i]->linear_matrices(omega, damping, stiffness);
}

void LinearStructure::speed_linear_matrices(double omega, std::vector<Triplet>* damping,
                                            std::vector<Triplet>* stiffness) const {
  append(ElementRole::speed_linear, omega, damping, stiffness);
}

void LinearStructure::refreshed_matrices(double omega, std::vector<Triplet>* damping,
                                         std::vector<Triplet>* stiffness) const {
  append(ElementRole::refreshed, omega, damping, stiffness);
}

void LinearStructure::check_declarations(double omega) const {
  for (size_t i = 0; i < elements_.size(); ++i)
    if (roles_[i] == ElementRole::folded) {
      demand_declared(speed_declaration_mismatch(*elements_[i], omega));
    }
}

SparseMatrix LinearStructure::damping(double omega) const {
#ifndef NDEBUG
  check_declarations(omega);
#endif
  std::vector<Triplet> t;
  speed_linear_matrices(omega, &t, nullptr);
  refreshed_matrices(omega, &t, nullptr);
  if (t.empty()) return c_folded_;
  return c_folded_ + sparse_from_triplets(size(), t);
}

SparseMatrix LinearStructure::stiffness(double omega) const {
#ifndef NDEBUG
  check_declarations(omega);
#endif
  std::vector<Triplet> t;
  speed_linear_matrices(omega, nullptr, &t);
  refreshed_matrices(omega, nullptr, &t);
  SparseMatrix k = model_.stiffness_at(omega) + k_folded_;
  if (!t.empty()) k += sparse_from_triplets(size(), t);
  return k;
}

}  // namespace rub
