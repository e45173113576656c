#pragma once
// The wipeout force of the paper's Fig 6 (PHYSICS.md section 3): the momentum
// given to the liner material a blade tip removes. It acts on the blade only
// (its reaction overcomes the inertia of the removed material and never reaches
// the casing).
//
// Formula: a flat tip section with chord c = cos(beta) e_a + sin(beta) e_t
// (beta, the stagger, measured from the axial direction) moves at the signed tip
// speed v = Omega R along e_t. The liner material at rest, struck inelastically
// by the frictionless face, takes the face's normal velocity |v| cos(beta) n,
// n = sign(v) (cos(beta) e_t - sin(beta) e_a) (the face normal towards the
// motion), at the mass rate m_dot = rho_L delta b_p |v| (delta the cut depth,
// b_p the axial track width). On the blade:
//   F_t = -rho_L delta b_p |v| v cos^2(beta),   F_a = +rho_L delta b_p |v| v cos(beta) sin(beta)
// beta = 0: full tip speed, pure drag; beta -> 90 deg: none. Its work rate is
// twice the kinetic energy flux (inelastic), and over a steady cut its impulse is
// -rho_L V_removed |v| cos(beta) n.
// Table: |F_w| = F(delta, |v|) measured, bilinear on a grid of depths (from 0,
// where F = 0) and speeds, with the same direction -n; outside the grid the
// force is not defined and force() returns Status::retry (shorten the step).
//
// stagger_from_points() gives beta from the LE and TE contact points:
// tan(beta) = R (dphi_TE - dphi_LE)/(z_TE - z_LE).

#include <filesystem>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"

namespace rub {

// Force on the blade tip in its (t, a) components and their partials with
// respect to the cut depth delta and the signed tip speed v.
struct WipeoutForce {
  double t = 0.0, a = 0.0;              // N
  double t_delta = 0.0, a_delta = 0.0;  // N/m
  double t_speed = 0.0, a_speed = 0.0;  // N s/m
};

// A measured force table: depths (m, strictly increasing from 0), speeds (m/s,
// strictly increasing, >= 0), forces[i * speeds.size() + k] = |F_w|(depth i,
// speed k), N, >= 0, zero in the first row.
struct WipeoutTable {
  std::vector<double> depths, speeds, forces;
};

// Reads a table file: '#' comments and blank lines skipped, commas or
// whitespace; the first row is a label then the speeds, each further row a depth
// then the forces at those speeds. Throws InputError naming the file, line and key.
WipeoutTable read_wipeout_table(const std::filesystem::path& path, const std::string& key);

struct WipeoutParams {
  double density = 0.0;  // rho_L, kg/m^3, >= 0
  double width = 0.0;    // b_p, m, >= 0
  double stagger = 0.0;  // beta, rad, in (-pi/2, pi/2]
  bool use_table = false;
  WipeoutTable table{};  // used when use_table
  std::string where{};   // "[element 3] wipeout" for messages
};

class Wipeout {
 public:
  // Throws InputError naming the key on bad parameters or a bad table.
  explicit Wipeout(WipeoutParams p);
  // The force for cut depth delta >= 0 and signed tip speed v; zero when
  // delta <= 0. Return value: ok, or retry when a table is left. No allocation.
  Status force(double delta, double v, WipeoutForce* out) const;
  double stagger() const { return p_.stagger; }
  bool active() const { return p_.use_table || p_.density > 0.0; }

 private:
  WipeoutParams p_;
  double cos_ = 1.0, sin_ = 0.0;
};

// beta (rad) from two contact points at radius R: angular offsets (rad, in the
// rotation sense) and axial positions (m) of the leading and trailing edge.
double stagger_from_points(double radius, double dphi_le, double dphi_te, double z_le, double z_te);

}  // namespace rub
