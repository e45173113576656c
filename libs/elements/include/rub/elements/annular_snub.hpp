#pragma once
// Distributed annular snub (the paper's "Enhanced Snubbing Model", Fig 2): a
// rotor centreline node and N virtual rotating blades, each a radial spring of
// stiffness k, against a casing that is either rigid with a prescribed clearance
// profile or a flexible ring of casing nodes of the model.
//
// Blade j (j = 1..N) sits at phi_j = theta + blade_angle + 2 pi (j - 1) / N, with
// e_r = (cos phi, sin phi) and e_t = (-sin phi, cos phi) (direction of rotation).
// Its radial incursion is
//   d_j = (u_rotor - u_casing(phi_j)) . e_r - c(phi_j, t),   c = clearance - profile reductions
// (casing_profile.hpp) and, when d_j > 0, the force on the rotor is
//   F_j = -k d_j e_r - mu k d_j s e_t
// (eqs 2-7 applied per blade: friction on the blade tip opposes its motion
// relative to the casing). s = sign(Omega) by default (the tip slides with the
// rotation); with `radius` rho, s = tanh(v_slip / v_reg) with
// v_slip = Omega rho + (v_rotor - v_casing) . e_t.
//
// Flexible ring: M casing nodes (x, y DOFs) at angles alpha_i. The casing
// displacement at a blade is the linear interpolation between the nearest pair
// of nodes bracketing phi_j, u_casing = (1 - w) u_a + w u_b, w = (phi - alpha_a) /
// (alpha_b - alpha_a) (cyclic); the casing receives -F_j with the same weights
// (the transpose of the interpolation, so the coupling conserves virtual work).
// The pair is found by index arithmetic on a bucket table built at construction
// (O(1) per blade), so the cost of evaluate() grows with the number of blades in
// contact, not with the ring size (besides zeroing the outputs).
//
// dofs(): rotor x, rotor y, then ring node 1 x, y, node 2 x, y, ... in the order given.
// Probes per blade j: "blade<j>.force" (normal contact force, N, >= 0),
// "blade<j>.incursion" (d_j, m; negative: open), "blade<j>.contact" (0/1).
// evaluate() does not allocate. With a large ring, evaluate_sparse() (the
// SparseJacobian capability) returns the Jacobians as triplets and avoids zeroing
// the dense (2 + 2M)^2 outputs.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rub/elements/casing_profile.hpp"
#include "rub/elements/element.hpp"
#include "rub/elements/sparse_jacobian.hpp"

namespace rub {

struct AnnularSnubParams {
  Index rotor_x = 0, rotor_y = 1;
  int blades = 1;                 // N >= 1
  double stiffness = 0.0;         // k per blade, N/m, > 0
  double clearance = 0.0;         // nominal radial clearance c0, m, >= 0
  double friction = 0.0;          // mu, >= 0
  double blade_angle = 0.0;       // rad, angle of blade 1 relative to theta
  std::vector<CasingProfileParams> profiles{};
  // Flexible ring (empty: rigid casing). Same length, >= 3 nodes, distinct angles.
  std::vector<Index> ring_x{}, ring_y{};
  std::vector<double> ring_angles{};  // rad
  std::optional<double> radius{};     // m: regularised Coulomb on the sliding velocity
  double slip_velocity = 1e-3;        // m/s
  std::string where{};
};

class AnnularSnub final : public Element, public SparseJacobian {
 public:
  // Throws InputError naming the key on invalid parameters.
  explicit AnnularSnub(const AnnularSnubParams& p);

  std::span<const Index> dofs() const override { return dofs_; }
  Traits traits() const override;
  Status evaluate(const Step& step, ConstVec q, ConstVec v, const History* committed, Vec force,
                  Mat* dfdq, Mat* dfdv, History* trial) const override;
  Index max_jacobian_entries() const override { return 36 * static_cast<Index>(blades()); }
  Status evaluate_sparse(const Step& step, ConstVec q, ConstVec v, const History* committed,
                         Vec force, std::vector<Triplet>* dfdq, std::vector<Triplet>* dfdv,
                         History* trial) const override;
  std::vector<std::string> probe_names() const override;
  void probe(const Step& step, ConstVec q, ConstVec v, const History* committed,
             Vec values) const override;
  std::string describe() const override { return description_; }

  int blades() const { return static_cast<int>(blade_cos_.size()); }
  Index ring_size() const { return static_cast<Index>(ring_angle_.size()); }
  // The interpolation of the ring at angle phi: local node positions (0-based,
  // in the given order) a, b and weights (1 - w, w). Rigid casing: returns false.
  bool ring_weights(double phi, Index* a, Index* b, double* wa, double* wb) const;

 private:
  struct Blade {
    double phi, cr, sr;  // angle and its cosine and sine
    Index a, b;          // ring node positions (-1: rigid)
    double wa, wb;
    double incursion;
  };
  // The force and the Jacobian contributions, each added through `add(which, row,
  // col, value)` (which: 0 dfdq, 1 dfdv); want_q / want_v say which are wanted.
  template <class Add>
  Status accumulate(const Step& step, ConstVec q, ConstVec v, Vec force, bool want_q,
                    bool want_v, Add&& add) const;
  // ct, st: cosine and sine of step.to.theta.
  Blade blade(const Step& step, double ct, double st, int j, ConstVec q) const;

  std::vector<Index> dofs_;
  double k_, c0_, mu_, rho_, v_reg_;
  bool regularised_;
  std::vector<double> blade_cos_, blade_sin_, blade_offset_;  // of blade_angle + 2 pi j / N
  CasingProfile profile_;
  // Ring: sorted angles (relative to the first sorted, in [0, 2 pi)), their
  // original positions, and the bucket table for the O(1) pair lookup.
  std::vector<double> ring_angle_;
  std::vector<Index> ring_order_;
  double ring_origin_ = 0.0;
  std::vector<Index> bucket_;
  double bucket_width_ = 1.0;
  std::string description_;
};

std::unique_ptr<Element> make_annular_snub(const AnnularSnubParams& p);

}  // namespace rub
