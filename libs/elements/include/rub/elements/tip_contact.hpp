#pragma once
// Blade-tip contact of one stage (issue 9; paper "Enhanced Snubbing Model",
// "Introduction of a dynamic blade model", Figs 2, 8, 13-15; PHYSICS.md sections
// 0, 4, 5): N blades with P contact points each (leading edge, mid-chord,
// trailing edge, or any list) against a casing that is rigid with a prescribed
// profile, a flexible ring of model nodes, or a casing centre node.
//
// Kinematics (all at step.to; phi_kp = theta + beta_k + dphi_p, beta_k =
// blade_angle + 2 pi k / N, dphi_p measured in the rotation sense, so a trailing
// edge has dphi_TE < dphi_LE):
//   D = R_p e_r(phi_kp) + T_R q_R + T_B q_B - X_S        (tip relative to the casing centre;
//                                                         D_z: axial motion from the point's station h_p)
//   T_R (rotor node x, y, z, rx, ry; any subset) = [[1,0,0,0,h_p],[0,1,0,-h_p,0],
//                                                   [0,0,1,R_p sin phi_kp,-R_p cos phi_kp]]
//   T_B q_B = Rot(theta + beta_k) Lambda(psi) Q(Phi_k) sum_n W_pn u_n
//     u_n the model-frame displacement of blade k's tip node n, Q(Phi_k) its model
//     frame -> blade (r, t, a), Lambda(psi) the lean (u_r' = cos psi u_r + sin psi u_t,
//     u_t' = -sin psi u_r + cos psi u_t: psi > 0 digs in), Rot(theta + beta_k) =
//     [e_r e_t e_z] at the blade's current angle (the blade's, not the point's, so a
//     rigid tip translation moves every point alike; PHYSICS.md 4 writes phi_kp).
//   rho = |D_xy| exactly (a lateral u_t raises it by u_t^2 / (2 R)), phi_c = atan2(D_y, D_x)
//   unwrapped about phi_kp, e_r = e_r(phi_c), e_t = e_t(phi_c).
//   E = rho - R_p - clearance + h(phi_c, t) - w_c(phi_c) - zeta tan(alpha)
//     h the casing profile's reduction (casing_profile.hpp), w_c = u_c(phi_c) . e_r the
//     ring's radial displacement (casing_ring.hpp), zeta = D_z - u_c,z, alpha the hade.
//   Projection (a point with radius = +infinity, the R -> infinity limit of the
//   above: annular_snub without a radius): rho - R_p -> D . e_r(phi_kp), phi_c = phi_kp.
// Forces: the normal law (tip_normal_law.hpp; PenaltyLaw without a liner) gives
// P, F_T, F_w from (E, phi_c); the tip force is
//   F = P (-e_r + tan(alpha) e_z) - (F_T / cos alpha) (s_t e_t + s_a g) + F_w,
//   g = sin(alpha) e_r + cos(alpha) e_z (the cone's generator, e_z without hade),
//   s the friction direction of the kernel (contact_kernel.hpp) on the sliding
//   velocity of the tip relative to the casing, v = dD/dt - du_c/dt in (e_t, g)
//   (dD/dt includes Omega R_p e_t and the rotation of the blade displacement), or
//   fixed (sign Omega, 0).
// Generalised forces (virtual work): rotor and blade tip nodes T^T F (the rotor
// gets the force and the moments (R_p e_r + h_p e_z) x F), the casing -(F - F_w)
// (centre node; ring nodes by the weights N). Jacobians exact, dense through
// evaluate() and as triplets (SparseJacobian); evaluate() does not allocate.
// Broad phase (tip_contact_screen.cpp): per evaluation, bounds of the rotor, blade
// and casing motion and of the profiles over each point's angular reach prove
// points open (E <= the law's open_below()) before their kinematics, so the cost
// per call follows the points in or near contact plus a few flops per point; the
// skipped points are exactly those the full path finds open (results
// bit-identical). A law that needs every point (a liner) turns it off.
//
// dofs(): rotor x, y[, z][, rx][, ry], then blade 1 tip node 1 x, y[, z], node 2, ...,
// blade 2, ..., then the casing centre node x, y[, z] or ring node 1 x, y[, z], ....
// Probes per point ("blade3.TE" or "blade3" for an unnamed point): .force (P, N),
// .incursion (E, m), .contact (0/1), .friction (|F_fr|, N), then the law's own.
// History: the law's (the element has no state of its own).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rub/elements/casing_profile.hpp"
#include "rub/elements/casing_ring.hpp"
#include "rub/elements/contact_kernel.hpp"
#include "rub/elements/contact_points.hpp"
#include "rub/elements/discontinuities.hpp"
#include "rub/elements/element.hpp"
#include "rub/elements/periodicity.hpp"
#include "rub/elements/sparse_jacobian.hpp"
#include "rub/elements/tip_normal_law.hpp"

namespace rub {
namespace detail {
struct TipWork;    // per-point scratch on the caller's stack (tip_contact_work.hpp)
struct TipScreen;  // the broad phase of one evaluation (tip_contact_work.hpp)
struct TipAngles;  // cosine and sine of the rotor angle of a step
}  // namespace detail

// Model rows of a node's translations; -1: the node has no such DOF.
struct NodeRows {
  Index x = -1, y = -1, z = -1;
};
struct RotorRows {
  Index x = -1, y = -1, z = -1, rx = -1, ry = -1;
};

struct TipPointParams {
  std::string name{};     // "LE"; empty: probes "blade3.force"
  double angle = 0.0;     // dphi_p, rad, in the rotation sense
  double axial = 0.0;     // h_p, m, from the rotor node's plane
  double radius = 0.0;    // R_p, m, > 0; +infinity: the projection (no rotor tilt, blades or hade)
  std::vector<double> weights{};  // W_pn over the blade's tip nodes (one per node)
};

struct TipContactParams {
  int blades = 1;                        // N >= 1
  double blade_angle = 0.0;              // rad, beta_0
  std::vector<TipPointParams> points{};  // P >= 1
  double clearance = 0.0;                // m, nominal radial clearance at each point's station
  double lean = 0.0;                     // psi, rad, |psi| <= 80 deg
  double hade = 0.0;                     // alpha, rad, |alpha| <= 80 deg
  std::optional<RotorRows> rotor{};      // absent: no rotor node
  // Blade tip nodes, [blade][node] (every blade the same count, <= kMaxTipNodes);
  // empty: rigid virtual blades.
  std::vector<std::vector<NodeRows>> tip_nodes{};
  // Phi_k per blade: the model-frame angle of the blade partition's radial
  // direction (empty: beta_k, a bladed disk in assembly coordinates; 0 for blades
  // modelled each with x radial).
  std::vector<double> blade_frames{};
  std::vector<CasingProfileParams> profiles{};
  std::vector<NodeRows> ring{};          // flexible casing ring (>= 3 nodes) ...
  std::vector<double> ring_angles{};     // ... at these angles, rad
  std::optional<NodeRows> casing_node{}; // or a casing centre node; neither: rigid casing
  std::shared_ptr<const TipNormalLaw> law{};  // required (PenaltyLaw without a liner)
  // The broad phase (tip_contact_screen.cpp) where the law allows it; false: every
  // point's kinematics and law at every evaluation (tests and benchmarks compare the
  // two: the results are bit-identical).
  bool broad_phase = true;
  FrictionParams friction{};
  std::string where{};
  std::string type = "tip_contact";      // for messages and describe()
};

class TipContact : public Element,
                   public SparseJacobian,
                   public ContactPoints,
                   public HarmonicFreeze,
                   public Discontinuities {
 public:
  static constexpr int kMaxTipNodes = 8;

  // Throws InputError naming the element, the key and the constraint.
  explicit TipContact(const TipContactParams& p);

  std::span<const Index> dofs() const override { return dofs_; }
  Traits traits() const override;
  std::unique_ptr<History> initial_history() const override;
  Status evaluate(const Step& step, ConstVec q, ConstVec v, const History* committed, Vec force,
                  Mat* dfdq, Mat* dfdv, History* trial) const override;
  Index max_jacobian_entries() const override;
  Status evaluate_sparse(const Step& step, ConstVec q, ConstVec v, const History* committed,
                         Vec force, std::vector<Triplet>* dfdq, std::vector<Triplet>* dfdv,
                         History* trial) const override;
  std::vector<std::string> probe_names() const override;
  void probe(const Step& step, ConstVec q, ConstVec v, const History* committed,
             Vec values) const override;
  std::string describe() const override { return description_; }

  int contact_points() const override { return static_cast<int>(points_.size()); }
  std::string contact_point_name(int i) const override;
  void contact_states(const Step& step, ConstVec q, ConstVec v, const History* committed,
                      std::span<unsigned char> in_contact) const override;
  double step_hint(const Step& step, ConstVec q, ConstVec v,
                   const History* committed) const override;
  // The profile's jumps (CasingProfile::discontinuities) met by every point:
  // theta = edge - the point's offset beta_k + dphi_p.
  void discontinuities(std::vector<double>* times,
                       std::vector<AngleMark>* angles) const override;

  // Harmonic balance (periodicity.hpp): a casing profile that moves in time or a
  // liner that wears makes the stage aperiodic; frozen() holds the profiles at t
  // (needs t) and freezes the liner at its initial wear (needs none).
  std::string aperiodic_reason(int revolutions) const override;
  std::unique_ptr<Element> frozen(std::optional<double> t) const override;
  std::string frozen_note() const override;

  int blades() const { return blades_; }
  int points_per_blade() const { return per_blade_; }
  const TipNormalLaw& law() const { return *law_; }
  const CasingRing& ring() const { return ring_; }

  // The broad phase at displacement q and step.to (tests, benchmarks): open[i] = 1
  // where point i is proved open without its kinematics (its E <= law().open_below(),
  // so evaluate() skips it); returns how many. Does not allocate.
  int proved_open(const Step& step, ConstVec q, std::span<unsigned char> open) const;

  // One point's state at step.to, for probes and tests.
  struct PointReport {
    TipKinematics kinematics;
    TipLoad load;
    double friction_force = 0.0;  // |F_fr|, N
    Eigen::Vector3d force = Eigen::Vector3d::Zero();  // F on the tip, stationary frame
  };
  PointReport report(const Step& step, ConstVec q, ConstVec v, const History* committed,
                     int point) const;

 private:
  struct Point {
    int blade = 0, track = 0;
    double offset = 0.0, cos_offset = 1.0, sin_offset = 0.0;  // beta_k + dphi_p
    double radius = 0.0, axial = 0.0;
    bool projection = false;
  };
  // Kinematics, law and force of point i, and (jacobians) its local Jacobian
  // rows; w->active says whether the point loads the structure.
  Status point(const Step& step, const detail::TipAngles& a, ConstVec q, ConstVec v,
               const History* committed, History* trial, int i, bool jacobians,
               detail::TipWork* w) const;
  // The broad phase (tip_contact_screen.cpp): bounds of this evaluation's motion,
  // then whether point i is proved open (E <= law().open_below()), so that it
  // needs neither its kinematics nor the law.
  void screen(const Step& step, ConstVec q, detail::TipScreen* s) const;
  bool clear(const detail::TipScreen& s, const detail::TipAngles& a, ConstVec q, int i) const;
  template <class Add>
  Status accumulate(const Step& step, ConstVec q, ConstVec v, const History* committed,
                    Vec force, bool want_q, bool want_v, History* trial, Add&& add) const;

  int blades_ = 0, per_blade_ = 0, tip_nodes_ = 0;
  std::vector<Point> points_;
  std::vector<std::string> names_;           // per point: "blade3.TE"
  std::vector<Index> dofs_;
  RotorRows rotor_{};                        // local positions (-1 absent)
  bool has_rotor_ = false, has_history_ = false;
  std::vector<NodeRows> tip_local_;          // [blade * tip_nodes_ + n]: local positions
  std::vector<double> weights_;              // [p * tip_nodes_ + n]
  std::vector<Eigen::Matrix3d> blade_map_;   // per blade: Lambda(psi) Q(Phi_k), constant
  std::vector<double> beta_cos_, beta_sin_;  // of beta_k
  std::vector<NodeRows> ring_local_;         // local positions of the ring nodes
  CasingRing ring_;
  std::optional<NodeRows> centre_local_;
  CasingProfile profile_;
  double clearance_ = 0.0, tan_hade_ = 0.0, cos_hade_ = 1.0, sin_hade_ = 0.0;
  std::shared_ptr<const TipNormalLaw> law_;
  bool broad_phase_ = true;
  FrictionParams friction_;
  std::vector<std::string> law_probes_;
  int max_columns_ = 0;
  double max_axial_ = 0.0;        // max |h_p|, m (broad phase)
  double min_radius_ = 0.0;       // min R_p, m
  double max_weight_sum_ = 0.0;   // max over points of sum_n |W_pn|
  bool periodic_ = true;
  std::string held_note_;  // frozen(): what was held
  std::string description_;
};

std::unique_ptr<Element> make_tip_contact(const TipContactParams& p);

}  // namespace rub
