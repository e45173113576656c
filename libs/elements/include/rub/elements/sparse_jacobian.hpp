#pragma once
// SparseJacobian: an optional capability of elements whose dofs() are many but
// whose Jacobians have few non-zero entries per call (annular_snub on a flexible
// casing ring: 2 + 2M dofs, at most 36 entries per blade in contact). The dense
// n x n outputs of Element::evaluate() must be zeroed whole, which costs O(M^2);
// this interface lets a solver take local triplets instead, so the cost grows with
// the blades in contact only. Solvers find it with dynamic_cast<const SparseJacobian*>;
// the force is identical to evaluate()'s.

#include <vector>

#include "rub/elements/element.hpp"

namespace rub {

class SparseJacobian {
 public:
  virtual ~SparseJacobian() = default;

  // Upper bound on the triplets one evaluate_sparse() call appends to each list.
  virtual Index max_jacobian_entries() const = 0;

  // As Element::evaluate, except that dfdq and dfdv (each may be null) are cleared
  // and then receive local (row, column, value) triplets into dofs(); entries with
  // the same (row, column) are to be summed (as Eigen's setFromTriplets does).
  // Does not allocate when the lists' capacity is >= max_jacobian_entries().
  virtual Status evaluate_sparse(const Step& step, ConstVec q, ConstVec v,
                                 const History* committed, Vec force, std::vector<Triplet>* dfdq,
                                 std::vector<Triplet>* dfdv, History* trial) const = 0;
};

}  // namespace rub
