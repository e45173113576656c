#pragma once
// Distributed annular snub (the paper's "Enhanced Snubbing Model", Fig 2): a
// rotor centreline node and N virtual rotating blades, each a radial spring of
// stiffness k, against a casing that is either rigid with a prescribed clearance
// profile or a flexible ring of casing nodes of the model. It is built on the
// blade-tip contact element (tip_contact.hpp) as a stage of N blades with one
// contact point each and rigid virtual blades.
//
// Blade j (j = 1..N) sits at phi_j = theta + blade_angle + 2 pi (j - 1) / N.
// Without `radius` the incursion is the projection
//   d_j = (u_rotor - u_casing(phi_j)) . e_r(phi_j) - c(phi_j, t),   c = clearance - profile reductions
// (casing_profile.hpp), the R -> infinity limit of the exact tip geometry, and
// friction has the fixed sense of the rotation: when d_j > 0 the force on the rotor is
//   F_j = -k d_j e_r - mu k d_j sign(Omega) e_t.
// With `radius` R the tip sits at R e_r(phi_j) + u_rotor and the exact geometry
// of tip_contact.hpp applies (rho = |tip - casing centre|, the contact angle
// phi_c, the normal e_r(phi_c)), with regularised Coulomb friction on the sliding
// velocity Omega R + whirl (s = tanh(v_slip / v_reg), v_reg = slip_velocity).
// Against the projection this changes the incursion by about u_t^2 / (2 R) (u_t
// the rotor displacement across the blade) and turns the normal by u_t / R.
//
// Flexible ring: M casing nodes (x, y DOFs) at angles alpha_i; the casing
// displacement at a blade is the linear interpolation between the nearest pair of
// nodes (casing_ring.hpp) and the casing receives the reaction with the same
// weights. The cost of evaluate() grows with the blades in contact, not with the
// ring size (besides zeroing dense outputs; evaluate_sparse() avoids that).
//
// dofs(): rotor x, rotor y, then ring node 1 x, y, node 2 x, y, ... in the order given.
// Probes per blade j: "blade<j>.force" (normal contact force, N, >= 0),
// "blade<j>.incursion" (d_j, m; negative: open), "blade<j>.contact" (0/1),
// "blade<j>.friction" (friction force, N). evaluate() does not allocate.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rub/elements/casing_profile.hpp"
#include "rub/elements/element.hpp"
#include "rub/elements/tip_contact.hpp"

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

// The annular snub as a tip-contact stage: one unnamed point per blade at the
// blade angle, rigid virtual blades, the penalty law (k, mu), the fixed friction
// sense without a radius and the sliding law with one.
TipContactParams tip_contact_params(const AnnularSnubParams& p);

class AnnularSnub final : public TipContact {
 public:
  // Throws InputError naming the key on invalid parameters.
  explicit AnnularSnub(const AnnularSnubParams& p);
  Index ring_size() const { return ring().size(); }
};

std::unique_ptr<Element> make_annular_snub(const AnnularSnubParams& p);

}  // namespace rub
