#pragma once
// Private to the tip-contact element: the per-point scratch that one evaluation
// fills on the caller's stack (fixed-capacity Eigen storage, so evaluate() never
// allocates), and the cosine and sine of the rotor angle shared by every point.

#include <Eigen/Core>
#include <cmath>

#include "rub/elements/tip_contact.hpp"

namespace rub::detail {

// Local columns one point can couple: rotor x, y, z, rx, ry; blade tip nodes
// x, y, z each; two ring nodes x, y, z (or a centre node).
constexpr int kTipMaxColumns = 5 + 3 * TipContact::kMaxTipNodes + 6;
using TipRow = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kTipMaxColumns>;
using TipCols = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kTipMaxColumns>;

struct TipAngles {
  explicit TipAngles(const Step& s)
      : theta(s.to.theta), c(std::cos(s.to.theta)), s(std::sin(s.to.theta)) {}
  double theta, c, s;
};

// The broad phase of one evaluation (tip_contact_screen.cpp): bounds of the
// element's DOF motion, from which a point is proved open (E <= the law's
// open_below()) without its kinematics. Fixed capacity: no allocation.
constexpr int kTipMaxWindows = 8;  // localised profiles bounded by their angular window
struct TipScreen {
  bool on = false;            // false: every point is evaluated
  double threshold = 0.0;     // the law's open_below() less a round-off margin
  double ux = 0.0, uy = 0.0;  // in-plane rotor node displacement less the centre node's
  double u = 0.0;             // |(ux, uy)|
  double rotor_z = 0.0;       // |z| of the rotor node plus the centre node's
  double tilt = 0.0;          // |(rx, ry)|
  double casing = 0.0;        // ring: max |u_xy| + |tan alpha| max |u_z|
  double everywhere = 0.0;    // bound of the profiles not bounded by a window (ovality, offset)
  int windows = 0;
  struct Window {
    double c = 1.0, s = 0.0;  // cosine and sine of the window's centre
    double cos_reach = -2.0;  // a point at angle phi is in reach when cos(phi - centre) >= it
    double height = 0.0;      // the profile's largest reduction, >= 0
  } window[kTipMaxWindows];
};

struct TipWork {
  TipKinematics kin;
  TipLoad load;
  bool active = false;                  // the point loads the structure
  double friction_force = 0.0;          // |F_fr|, N
  Eigen::Vector3d force = Eigen::Vector3d::Zero();         // F on the tip
  Eigen::Vector3d casing_force = Eigen::Vector3d::Zero();  // F - F_w (what the casing reacts)
  // The point's local columns (when active): element-local DOF, the map a_j
  // (tip motion per unit q_j, = force map: f_j = a_j . F), its phi derivatives
  // and flags.
  int m = 0;
  Index col[kTipMaxColumns];
  bool casing[kTipMaxColumns];  // receives -(F - F_w)
  bool ring[kTipMaxColumns];    // a ring node: enters E and the sliding velocity explicitly
  TipCols a, aphi, bphi;        // aphi = d a / d phi_kp; bphi = d a / d phi_c (ring weights)
  // Jacobian rows (when asked): state derivatives d(E, phi_c, v_t, v_g)/dq, d(v_t, v_g)/dv,
  // and per column the coefficients of f_j's derivative along them.
  TipRow dE, dphi, dvt_q, dvg_q, dvt_v, dvg_v;
  TipRow bE, bphi_c, bvt, bvg;
};

}  // namespace rub::detail
