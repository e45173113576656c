#pragma once
// Centreline snub, the NLRGAP equivalent (paper eqs 2-7, with the two misprints
// fixed as DESIGN.md says): a rotor centreline node against a stator node or
// ground, in the x-y plane.
//   d = x_r - x_s,  R = |d| (eq 2),  R_i = R - c (eq 3),  contact when R_i > 0
//   n = d / R (the unit vector divides by R, not by R_i),  t = (-n_y, n_x)
//   (t points in the direction of rotation, +theta, for a point of the rotor).
//   F_N = k R_i (eq 4),  F_T = mu F_N s (eq 5)
//   force on the rotor  F = -F_N n - F_T t   (eqs 6-7),  on the stator -F.
// s is the friction sense: the tangential force on the rotor opposes the
// sliding velocity of the rotor surface relative to the stator. The normal law
// and s come from the shared contact kernel (contact_kernel.hpp).
//   default (no radius): s = sign(Omega), fixed by the rotation as in NLRGAP;
//   with `radius` rho:   s = tanh(v_slip / v_reg), the regularised Coulomb law on
//                        v_slip = Omega rho + (v_r - v_s) . t (surface speed plus
//                        whirl), v_reg = slip_velocity (m/s, default 1e-3).
// The force is continuous (C0) at R = c and smooth on each side; Jacobians are
// exact on each side. Probes: normal_force (N, >= 0), friction_force (N, along
// -t on the rotor), incursion (R_i, m, negative when open), contact (0/1).
// ContactPoints: one point, "contact" (R_i > 0). Its step hint is the time the
// gap takes to close at the current approach speed, R_gap / (-dR_gap/dt), when
// the snub is open and closing and that time is at least a quarter of the last
// step (so the marcher ends a step near the onset instead of stepping over it
// and rejecting); otherwise no wish.

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "rub/elements/contact_kernel.hpp"
#include "rub/elements/contact_points.hpp"
#include "rub/elements/element.hpp"

namespace rub {

struct CentrelineSnubParams {
  Index rotor_x = 0, rotor_y = 1;
  Index stator_x = -1, stator_y = -1;  // both -1: ground
  double clearance = 0.0;              // c, m, >= 0
  double stiffness = 0.0;              // k, N/m, > 0
  double friction = 0.0;               // mu, >= 0
  std::optional<double> radius{};      // rho, m, > 0: regularised Coulomb on v_slip
  double slip_velocity = 1e-3;         // v_reg, m/s, > 0
  std::string where{};
};

class CentrelineSnub final : public Element, public ContactPoints {
 public:
  explicit CentrelineSnub(const CentrelineSnubParams& p);
  std::span<const Index> dofs() const override { return {dofs_.data(), n_}; }
  Traits traits() const override;
  Status evaluate(const Step& step, ConstVec q, ConstVec v, const History* committed, Vec force,
                  Mat* dfdq, Mat* dfdv, History* trial) const override;
  std::vector<std::string> probe_names() const override;
  void probe(const Step& step, ConstVec q, ConstVec v, const History* committed,
             Vec values) const override;
  std::string describe() const override { return description_; }

  int contact_points() const override { return 1; }
  std::string contact_point_name(int) const override { return "contact"; }
  void contact_states(const Step& step, ConstVec q, ConstVec v, const History* committed,
                      std::span<unsigned char> in_contact) const override;
  double step_hint(const Step& step, ConstVec q, ConstVec v,
                   const History* committed) const override;

 private:
  // Relative displacement and velocity of rotor and stator.
  void relative(ConstVec q, ConstVec v, Eigen::Vector2d* d, Eigen::Vector2d* w) const;
  struct Local {
    double incursion = 0.0, normal = 0.0, tangential = 0.0;
  };
  // Force on the rotor (fx, fy) and its derivatives with respect to the
  // relative displacement d and velocity w = d'. Returns the scalars for probes.
  Local rotor_force(double omega, const Eigen::Vector2d& d, const Eigen::Vector2d& w,
                    Eigen::Vector2d* f, Eigen::Matrix2d* dfdd, Eigen::Matrix2d* dfdw) const;

  std::array<Index, 4> dofs_;
  size_t n_;
  double c_, k_, mu_, rho_, v_reg_;
  bool regularised_;
  FrictionParams friction_;
  std::string description_;
};

std::unique_ptr<Element> make_centreline_snub(const CentrelineSnubParams& p);

}  // namespace rub
