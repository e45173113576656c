#pragma once
// Prescribed casing clearance profiles for annular_snub (DESIGN.md element 5):
// the radial clearance seen by a blade at angle phi (stationary frame) at time t,
//   c(phi, t) = c0 - sum_i reduction_i(phi, t),
// so a positive reduction brings the casing closer (more incursion).
// Profile kinds (angles in rad, heights in m; dphi = phi - angle(t) wrapped):
//   high_spot  angle, width, height: height cos^2(pi dphi / width) for |dphi| < width/2
//   ramp       angle, width, height, fall (default 0): rises linearly from 0 at
//              `angle` to height at angle + width (in the direction of rotation),
//              then falls back to 0 over `fall` (0: a step)
//   segment    angle, width, height, taper (default 0): height on |dphi| <= width/2 - taper,
//              falling to 0 at |dphi| = width/2 by the C1 cubic S(x) = 3x^2 - 2x^3 of
//              x = (width/2 - |dphi|)/taper (taper 0: sharp edges); an annular segment,
//              with `rate` advancing radially in time (PHYSICS.md section 6: the liner
//              keeps its datum on the casing, so each pass meets fresh material)
//   ovality    lobes (n >= 1), amplitude, angle: amplitude cos(n dphi)
//   offset     dx, dy (m, displacement of the casing centre), vx, vy (m/s, default 0):
//              reduction = -(dx + vx t) cos phi - (dy + vy t) sin phi
// Motion in time (every kind but offset):
//   angular_speed (rad/s, default 0): angle(t) = angle + angular_speed t
//   rate (m/s) and start (s, default 0): the height (amplitude) grows as
//     rate (t - start), from 0 at `start`, capped at `height` when height is given
//     (h = v_adv clamp(t - t0, 0, t1 - t0) with t1 = start + height/rate).

#include <limits>
#include <string>
#include <vector>

#include "rub/elements/discontinuities.hpp"

namespace rub {

enum class ProfileKind { high_spot, ramp, segment, ovality, offset };

struct CasingProfileParams {
  ProfileKind kind = ProfileKind::high_spot;
  double angle = 0.0;          // rad
  double width = 0.0;          // rad, (0, 2 pi]
  double height = std::numeric_limits<double>::quiet_NaN();  // m; NaN: unlimited (rate only)
  double fall = 0.0;           // rad, ramp only
  double taper = 0.0;          // rad, segment only: width of each C1 edge, [0, width/2]
  int lobes = 2;               // ovality only
  double dx = 0.0, dy = 0.0, vx = 0.0, vy = 0.0;  // offset only
  double angular_speed = 0.0;  // rad/s
  double rate = 0.0;           // m/s; 0: the height is constant
  bool has_rate = false;
  double start = 0.0;          // s
  std::string where{};         // "[element 3] profiles[2]" for messages
};

class CasingProfile {
 public:
  CasingProfile() = default;
  // Throws InputError naming the key on invalid values.
  explicit CasingProfile(std::vector<CasingProfileParams> profiles);
  // Sum of the reductions at angle phi (rad, any value) and time t.
  double reduction(double phi, double t) const;
  // The same, and its slope d reduction / d phi in *slope (exact on each piece;
  // at a kink, a segment edge or a ramp's step, the slope of the piece phi is in).
  double reduction(double phi, double t, double* slope) const;
  bool empty() const { return profiles_.empty(); }
  // The profiles as given (the tip-contact broad phase bounds them).
  const std::vector<CasingProfileParams>& params() const { return profiles_; }
  // The height (amplitude) profile p has at time t (the growth by `rate`).
  static double height_at(const CasingProfileParams& p, double t);
  // Harmonic balance (periodicity.hpp; casing_profile_freeze.cpp): empty when no
  // profile moves in time, else the first moving one's key and why.
  std::string aperiodic_reason() const;
  // The profiles held at their state at time t (s): angles turned by
  // angular_speed t, heights grown to their value at t, offsets moved; constant in time.
  CasingProfile frozen_at(double t) const;
  // The profile's jumps in the stationary frame (discontinuities.hpp): the casing
  // angles (moving at angular_speed) where the reduction jumps -- a segment's edges
  // without taper, a ramp's vertical fall (fall = 0) -- appended to *angles, and
  // the times where a growing height starts or stops (start, start + height/rate)
  // to *times. Kinks within a profile (a ramp's foot) are not marked.
  void discontinuities(std::vector<double>* times, std::vector<AngleMark>* angles) const;

 private:
  static double one(const CasingProfileParams& p, double phi, double t, double* slope);
  std::vector<CasingProfileParams> profiles_;
};

// "high_spot" | "ramp" | "segment" | "ovality" | "offset"; false when unknown.
bool parse_profile_kind(const std::string& name, ProfileKind* kind);

struct TableDeclaration;
class DeclaredParams;
// The keys of one profile table (`profile = { kind = ..., ... }` or an entry of
// `profiles = [...]`), for the elements that take casing profiles.
const TableDeclaration& casing_profile_declaration();
// Reads and checks one profile table declared by casing_profile_declaration().
CasingProfileParams read_casing_profile(const DeclaredParams& p);

}  // namespace rub
