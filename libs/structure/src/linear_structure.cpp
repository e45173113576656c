// Element classification and the assembly of C(W), K(W) (see linear_structure.hpp).

#include "rub/structure/linear_structure.hpp"

#include <algorithm>
#include <cmath>

#include "rub/model/error.hpp"

namespace rub {
namespace {

// Speeds at which linear elements are probed for speed dependence (rad/s).
constexpr double kProbeSpeeds[] = {0.0, 377.0, 1234.5};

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

bool has(std::initializer_list<ElementRole> roles, ElementRole r) {
  return std::find(roles.begin(), roles.end(), r) != roles.end();
}

}  // namespace

const char* role_name(ElementRole role) {
  switch (role) {
    case ElementRole::folded: return "folded";
    case ElementRole::speed_linear: return "speed_linear";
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
  std::vector<Triplet> c[3], k[3];
  for (int i = 0; i < 3; ++i) e.linear_matrices(kProbeSpeeds[i], &c[i], &k[i]);
  for (int i = 1; i < 3; ++i)
    if (!nearly_equal(c[0], c[i]) || !nearly_equal(k[0], k[i])) return true;
  return false;
}

ElementRole classify_element(const Element& e) {
  const Traits t = e.traits();
  if (t.state_independent) return ElementRole::load;
  if (!t.linear || t.has_history) return ElementRole::nonlinear;
  std::vector<Triplet> c, k;
  if (!e.linear_matrices(0.0, &c, &k)) return ElementRole::nonlinear;
  return element_is_speed_dependent(e) ? ElementRole::speed_linear : ElementRole::folded;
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
    if (r == ElementRole::folded) e->linear_matrices(0.0, &c, &k);
    if (r == ElementRole::speed_linear) speed_dependent_ = true;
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

void LinearStructure::speed_linear_matrices(double omega, std::vector<Triplet>* damping,
                                            std::vector<Triplet>* stiffness) const {
  for (size_t i = 0; i < elements_.size(); ++i)
    if (roles_[i] == ElementRole::speed_linear)
      elements_[i]->linear_matrices(omega, damping, stiffness);
}

SparseMatrix LinearStructure::damping(double omega) const {
  std::vector<Triplet> t;
  speed_linear_matrices(omega, &t, nullptr);
  if (t.empty()) return c_folded_;
  return c_folded_ + sparse_from_triplets(size(), t);
}

SparseMatrix LinearStructure::stiffness(double omega) const {
  std::vector<Triplet> t;
  speed_linear_matrices(omega, nullptr, &t);
  SparseMatrix k = model_.stiffness_at(omega) + k_folded_;
  if (!t.empty()) k += sparse_from_triplets(size(), t);
  return k;
}

}  // namespace rub
