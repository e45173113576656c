#pragma once
// Gyroscopic moments of a spinning disk on a rotor centreline node (DESIGN.md
// element 2): f = -Omega G v on the node's (rx, ry), with
//   G = Ip [[0, 1], [-1, 0]]:   f_rx = -Ip Omega v_ry,   f_ry = +Ip Omega v_rx.
// Derivation: for small tilts the spin axis is (ry, -rx, 1), so the angular
// momentum is H = (Id rx' + Ip Omega ry, Id ry' - Ip Omega rx, Ip Omega) and
// dH/dt = applied moment gives Id rx'' + Ip Omega ry' = M_x, Id ry'' - Ip Omega rx' = M_y.
// With rotation positive about +z this makes the forward whirl stiffen: on a disk
// with tilt stiffness kr the forward whirl frequency is
//   (Ip Omega + sqrt(Ip^2 Omega^2 + 4 Id kr)) / (2 Id), rising with speed,
// and the backward one falls. The Omega-dot terms (Ip Omega' ry, -Ip Omega' rx)
// are left out: they are negligible for the slow speed changes of rub runs.
// Linear with a speed-dependent damping matrix C(Omega) = Omega G (linear_matrices()).

#include <array>
#include <memory>
#include <string>

#include "rub/elements/element.hpp"

namespace rub {

struct GyroscopicParams {
  Index dof_rx = 0;
  Index dof_ry = 1;
  double polar_inertia = 0.0;  // Ip, kg m^2, >= 0
  std::string where{};
};

class Gyroscopic final : public Element {
 public:
  explicit Gyroscopic(const GyroscopicParams& p);
  std::span<const Index> dofs() const override { return dofs_; }
  Traits traits() const override;
  // Uses step.to.omega.
  Status evaluate(const Step& step, ConstVec q, ConstVec v, const History* committed, Vec force,
                  Mat* dfdq, Mat* dfdv, History* trial) const override;
  bool linear_matrices(double omega, std::vector<Triplet>* damping,
                       std::vector<Triplet>* stiffness) const override;
  std::string describe() const override { return description_; }

 private:
  std::array<Index, 2> dofs_;
  double ip_;
  std::string description_;
};

std::unique_ptr<Element> make_gyroscopic(const GyroscopicParams& p);

}  // namespace rub
