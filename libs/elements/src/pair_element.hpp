#pragma once
// PairElement: the shared body of cubic_spring, gap_spring and dashpot (private
// to the element library), and the declaration of their `dof` / `dofs` keys.
// An element on one DOF against ground or on a pair (a, b), whose force on a is
// a scalar law of the relative displacement u = q_a - q_b and velocity
// w = v_a - v_b, and whose force on b is the reaction (dof_pair.hpp).

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "element_support.hpp"
#include "rub/elements/dof_pair.hpp"
#include "rub/elements/element.hpp"
#include "rub/elements/element_declaration.hpp"

namespace rub::detail {

class PairElement : public Element {
 public:
  PairElement(Index a, Index b, const std::string& where, const std::string& type)
      : dofs_{a, b}, n_(b == kGround ? 1 : 2), describe_(detail::describe_element(where, type)) {
    if (a < 0) detail::bad_param(where, type, "dof", static_cast<double>(a), "must be a model row");
    if (b != kGround && (b < 0 || b == a))
      detail::bad_param(where, type, "dof_b", static_cast<double>(b),
                        "must be ground or a row other than dof_a");
  }

  std::span<const Index> dofs() const override { return {dofs_.data(), n_}; }
  std::string describe() const override { return describe_; }

  Status evaluate(const Step&, ConstVec q, ConstVec v, const History*, Vec force, Mat* dfdq,
                  Mat* dfdv, History*) const override {
    const double u = n_ == 2 ? q[0] - q[1] : q[0];
    const double w = n_ == 2 ? v[0] - v[1] : v[0];
    double dfdu = 0.0, dfdw = 0.0;
    const double f = law(u, w, &dfdu, &dfdw);
    force[0] = f;
    if (n_ == 2) force[1] = -f;
    // d f_a / d q_a = dfdu, d f_a / d q_b = -dfdu; f_b = -f_a.
    auto fill = [this](Mat* jac, double d) {
      if (!jac) return;
      (*jac)(0, 0) = d;
      if (n_ == 2) {
        (*jac)(0, 1) = -d;
        (*jac)(1, 0) = -d;
        (*jac)(1, 1) = d;
      }
    };
    fill(dfdq, dfdu);
    fill(dfdv, dfdw);
    return std::isfinite(f) ? Status::ok : Status::retry;
  }

 protected:
  // Force on dof a and its derivatives with respect to u and w.
  virtual double law(double u, double w, double* dfdu, double* dfdw) const = 0;
  Index a() const { return dofs_[0]; }
  Index b() const { return dofs_[1]; }
  bool grounded() const { return n_ == 1; }

 private:
  std::array<Index, 2> dofs_;
  size_t n_;
  std::string describe_;
};

// The `dof` and `dofs` keys, read by DeclaredParams::dof_pair().
inline std::vector<KeyDeclaration> dof_pair_keys() {
  return {
      {.name = "dof",
       .kind = KeyKind::dof,
       .fallback = decl::absent("one of dof, dofs"),
       .meaning = "the DOF a, against ground"},
      {.name = "dofs",
       .kind = KeyKind::dofs,
       .fallback = decl::absent("one of dof, dofs"),
       .constraint = "two different DOFs",
       .meaning = "[a, b]: between a and b, u = q_a - q_b (b may be \"ground\")"},
  };
}
inline const char* dof_pair_rule() { return "give either dof or dofs = [a, b]"; }

// keys = dof, dofs, then `more`.
inline std::vector<KeyDeclaration> with_dof_pair(std::vector<KeyDeclaration> more) {
  std::vector<KeyDeclaration> keys = dof_pair_keys();
  for (auto& k : more) keys.push_back(std::move(k));
  return keys;
}

}  // namespace rub::detail
