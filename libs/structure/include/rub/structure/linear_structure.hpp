#pragma once
// LinearStructure: the linear part of the equations of motion that both solvers
// build on (DESIGN.md: what both need lives below them),
//   M q'' + C(W) q' + K(W) q = f_nl(q, q', t) + p(t)        (paper eq (1)),
// with W the rotor speed. It owns the one classification of the elements and the
// one assembly of C(W) and K(W); the time marcher (libs/timedomain) and harmonic
// balance (libs/harmonic) both take their matrices and element sets from here.
//
// Every element has one role:
//  - folded: linear (traits().linear, no history, linear_matrices() succeeds) and
//    declared speed independent (Traits::speed = none: a dashpot, damping from
//    K0): summed once into folded_damping() and folded_stiffness();
//  - speed_linear: linear, declared speed = exact (gyroscopics): matrices that
//    change with W, and an evaluate() exact at the step's W and W';
//  - refreshed: linear, declared speed = refreshed (damping built from K(W)):
//    solvers take linear_matrices(W) at their reference speed (each harmonic
//    balance point; the marcher's factorisation speed, refreshed as W moves);
//  - load: a state-independent force p(t) (traits().state_independent);
//  - nonlinear: every other element (contacts, springs with a law, history).
// The speed dependence is declared by the element, never guessed from probes
// (issue 16 item 3). The declaration is checked: an element declared speed
// independent whose matrices differ at 377 or 1234.5 rad/s from those at 0 stops
// the construction (RUB_DEMAND, naming it), and debug builds check it again at
// every speed damping(W), stiffness(W) or check_declarations(W) are asked for
// (the marcher asks at each refresh), so a dependence that starts above the
// probes fails there, loudly, instead of being folded away.
//
// damping(W) and stiffness(W) assemble the whole C(W) and K(W): the model's
// K(W) (square law and modulus factor, linear_model.hpp) plus every linear
// element's matrices at W. Immutable after construction.

#include <initializer_list>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/model/linear_model.hpp"

namespace rub {

enum class ElementRole { folded, speed_linear, refreshed, load, nonlinear };

// "folded" | "speed_linear" | "refreshed" | "load" | "nonlinear".
const char* role_name(ElementRole role);

// The role of one element (see above).
ElementRole classify_element(const Element& e);

// Whether a linear element declares matrices that change with the speed
// (Traits::speed is exact or refreshed).
bool element_is_speed_dependent(const Element& e);

// Empty when e's declaration holds at omega; otherwise what is wrong: e is a
// linear element declared speed independent (Traits::speed = none) whose
// linear_matrices(omega) differ from linear_matrices(0) (relative 1e-13 of the
// largest entry). Always empty for the other elements.
std::string speed_declaration_mismatch(const Element& e, double omega);

// Global triplets -> an n x n sparse matrix (duplicates summed).
SparseMatrix sparse_from_triplets(Index n, const std::vector<Triplet>& triplets);

class LinearStructure {
 public:
  // model and the elements must outlive the object. Throws InputError when an
  // element reads a row outside the model.
  LinearStructure(const LinearModel& model, std::vector<const Element*> elements);

  const LinearModel& model() const { return model_; }
  Index size() const { return model_.size(); }
  // Every element, in the order given, and its role.
  const std::vector<const Element*>& elements() const { return elements_; }
  ElementRole role(size_t i) const { return roles_[i]; }
  // The elements with one of the given roles, in the order given.
  std::vector<const Element*> elements_with(std::initializer_list<ElementRole> roles) const;
  // The sorted union of dofs() of the elements with one of the given roles.
  std::vector<Index> dofs_of(std::initializer_list<ElementRole> roles) const;

  // C and K of the folded elements (speed independent), n x n.
  const SparseMatrix& folded_damping() const { return c_folded_; }
  const SparseMatrix& folded_stiffness() const { return k_folded_; }
  // The model's K(W) changes with W, or a speed_linear or refreshed element exists.
  bool speed_dependent() const { return speed_dependent_; }

  // The speed_linear elements' C(W) and K(W) as global triplets, appended (either
  // pointer may be null).
  void speed_linear_matrices(double omega, std::vector<Triplet>* damping,
                             std::vector<Triplet>* stiffness) const;
  // The same for the refreshed elements.
  void refreshed_matrices(double omega, std::vector<Triplet>* damping,
                          std::vector<Triplet>* stiffness) const;
  bool has_refreshed() const { return has_refreshed_; }
  // Stops (RUB_DEMAND) naming the element when a folded element's matrices at
  // omega differ from those it was folded with (speed_declaration_mismatch()).
  void check_declarations(double omega) const;
  // The assembled C(W) = folded C + speed_linear and refreshed C(W), and
  // K(W) = K_model(W) + folded K + speed_linear and refreshed K(W).
  SparseMatrix damping(double omega) const;
  SparseMatrix stiffness(double omega) const;

 private:
  const LinearModel& model_;
  std::vector<const Element*> elements_;
  std::vector<ElementRole> roles_;
  SparseMatrix c_folded_, k_folded_;
  bool speed_dependent_ = false;
  bool has_refreshed_ = false;
  void append(ElementRole role, double omega, std::vector<Triplet>* damping,
              std::vector<Triplet>* stiffness) const;
};

}  // namespace rub
