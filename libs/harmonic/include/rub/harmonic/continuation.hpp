#pragma once
// One harmonic-balance point at a constant speed, and continuation over the
// rotor speed by pseudo-arclength (DESIGN.md, "Harmonic balance").
//
// Continuation works in z = (kappa x, omega): kappa = |to - from| / a with a the
// amplitude scale (options.amplitude_scale, or the largest coefficient of the
// linear response sampled over the range), so the arclength step is in rad/s and a change of the
// coefficients by a counts like crossing the whole speed range. Each step:
//   1. tangent t: the null vector of [dr/dx / kappa, dr/domega], oriented along
//      the previous tangent (the first along to - from);
//   2. predictor z_p = z + ds t; corrector on r = 0 and t . (z - z_p) = 0;
//   3. on success the step grows or shrinks with the corrector's effort
//      (ds *= clamp(target_iterations / iterations, 1/2, 2)); on failure, or a
//      tangent turning by more than max_tangent_angle, it is halved; below
//      min_step the branch is lost ("continuation lost");
//   4. a sign change of the omega-component of the tangent is a turning point;
//   5. where the step would fall below min_step, the branch may have a corner (a
//      non-smooth turning point: a contact branch meeting the free orbit at
//      grazing). A mirrored predictor (the coefficients' trend kept, the speed
//      reversed) is tried from the last accepted step down to min_step; a point
//      found that is not back on the branch just followed passes the corner,
//      which counts as a turning point (and in `corners`). Otherwise the branch
//      is lost ("continuation lost").
// The start is the linear solution at from_omega, corrected at fixed speed.
// Every accepted point is handed to the callback at once (so a writer can flush
// as it goes); the points found before a failure stay delivered.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/harmonic/corrector.hpp"
#include "rub/harmonic/options.hpp"
#include "rub/harmonic/solution.hpp"
#include "rub/harmonic/system.hpp"

namespace rub {

using PointCallback = std::function<void(const Solution&)>;

// A Solution from converged unknowns x at omega: every DOF's coefficients and
// the stability by options.stability ("both": Hill decides `stable`, shooting's
// multipliers are kept when Hill cannot run).
Solution make_solution(HarmonicSystem& system, const Eigen::VectorXd& x, double omega,
                       const CorrectorResult& corrector, const HarmonicOptions& options);

// One point at speed omega, from `start` (unknowns) or, if null, the linear
// solution. When the linear guess does not converge (a strong rub point, whose
// phase is far from the free orbit's), the branch is followed up by continuation
// from 0.5, then 0.25, of the speed (no stability on the way) and the point is
// corrected from its end; the summary's message then says so. The point found
// that way is the one connected to the branch below.
HarmonicSummary solve_point(HarmonicSystem& system, double omega, const HarmonicOptions& options,
                            const PointCallback& on_point, const Eigen::VectorXd* start = nullptr);

// Continuation from options.from_omega to options.to_omega. `last`, if not null,
// receives the unknowns of the point at to_omega when it is reached.
HarmonicSummary continuation(HarmonicSystem& system, const HarmonicOptions& options,
                             const PointCallback& on_point, Eigen::VectorXd* last = nullptr);

// Builds the system and runs one point (from_omega == to_omega) or a continuation.
HarmonicSummary run_harmonic(const LinearModel& model, std::vector<const Element*> elements,
                             const HarmonicOptions& options, const PointCallback& on_point);

}  // namespace rub
