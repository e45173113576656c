#pragma once
// Gyroscopic moments of a spinning disk on a rotor centreline node (DESIGN.md
// element 2), with the terms of a changing spin speed:
//   f = -Omega G v - Omega' G q on the node's (rx, ry),  G = Ip [[0, 1], [-1, 0]]:
//   f_rx = -Ip (Omega v_ry + Omega' ry),   f_ry = +Ip (Omega v_rx + Omega' rx).
// Derivation: for small tilts the spin axis is (ry, -rx, 1), so the angular
// momentum is H = (Id rx' + Ip Omega ry, Id ry' - Ip Omega rx, Ip Omega) and
// dH/dt = applied moment gives
//   Id rx'' + Ip Omega ry' + Ip Omega' ry = M_x,  Id ry'' - Ip Omega rx' - Ip Omega' rx = M_y,
// i.e. with z = rx + i ry: Id z'' - i Ip (Omega z)' = M_x + i M_y. A free disk thus
// keeps H: Id z' - i Ip Omega z is constant through a spin-up (without the Omega'
// term it is not), and one precessing with H = 0 keeps its tilt |z| while its
// phase follows (Ip/Id) theta(t) (tests/timedomain/test_spin_up.cpp).
// With rotation positive about +z the forward whirl stiffens: on a disk with tilt
// stiffness kr the forward whirl frequency is
//   (Ip Omega + sqrt(Ip^2 Omega^2 + 4 Id kr)) / (2 Id), rising with speed,
// and the backward one falls.
// Linear: linear_matrices(omega) gives C(Omega) = Omega G at constant speed; the
// Omega' G q part (a skew, circulatory stiffness) is in evaluate(), which reads
// Instant::omega_dot, so the marcher, which takes speed-dependent linear elements'
// exact force from evaluate(), includes it; harmonic balance runs at constant speed.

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
  // Uses step.to.omega and step.to.omega_dot.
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
