#!/usr/bin/python3
"""Tolerance proportionality of rubtm on the validation suites' transient cases (issue 13 item 1).

For each case below: rubtm with the default error control (error per unit step over the
whole run, error_time = "duration"; the case's own dt_max) at tolerance T = 1e-3 .. 1e-6
(fewer where a run is costly, stated per case), against a tight reference run: the same
control at `ref_tol` with dt_max / 4 (the dynamic-blade cases: error per step, error_time 0,
as before). The suites themselves pin error_time = 0.1 s (the tolerances they were tuned
with); here each run sets error_time = "duration", what a case file without the key gets.
Printed per run: steps, CPU time (user + sys of the rubtm process), the error of the named
output's peak (| max|x| - max|x_ref| | / max|x_ref|) and of its history (max over the output
rows of |x - x_ref| / max|x_ref|), the history error over the tolerance, the ratio per decade,
and whether dt_max held the step (fewer than 1.25 duration / dt_max steps). The reference's
own error is estimated from a check run at dt_max / 2 (10 ref_tol; for a reference per run,
the error per step at 1e-12, another control on the other ladder): its difference from the
reference; rows below it are flagged. A closing line per case says whether every decade
above the reference's level is proportional (ratio >= 5), or its looser run sat at dt_max or
the decade left the step unmoved (fewer than 1.1x the steps: dt_max or the event rules hold
it) with the looser run's error within its tolerance (then the error cannot fall in
proportion); and the worst error over the tolerance. Windows are shortened where a full run is costly
(the `sets` of each case say how). Never asserts timings; exits non-zero only when a run
fails.

Usage: bench_validation_precision.py RUBTM REPO_ROOT [case name ...] [--tol 1e-3,1e-4]
(output folders under a fresh temporary directory, removed at the end)
"""

import json
import os
import resource
import subprocess
import sys
import tempfile
import tomllib

import numpy as np

# name, case file (relative to the repository), output channel, --set overrides
# (the suite-like run, shortened), tolerances, reference: (error_time of the reference,
# "duration" or 0 for error per step; its tolerance).
T4 = [1e-3, 1e-4, 1e-5, 1e-6]
CASES = [
    ("duffing", "validation/duffing/duffing.toml", "q1",
     # omega 1.2 rad/s, 30 periods, dt_max = interval = period / 256 (as the suite sets)
     ["speed.omega=1.2", "timedomain.duration=157.07963267948966",
      "timedomain.dt_max=0.020453077", "output.interval=0.020453077"],
     T4, ("duration", 1e-8)),
    ("gap_free", "validation/gap/gap_free.toml", "q1", [], T4, ("duration", 1e-8)),
    ("gap_forced", "validation/gap/gap_forced.toml", "q1",
     ["timedomain.duration=100"], T4, ("duration", 1e-8)),
    ("chain3", "validation/linear/chain3.toml", "m1.x", [], T4, ("duration", 1e-8)),
    ("jeffcott_rub", "validation/jeffcott/jeffcott_rub.toml", "disk.x", [], T4,
     ("duration", 1e-8)),
    ("multiblade", "validation/multiblade/multiblade.toml", "disk.x",
     ["output.fft_channels=[\"disk.x\"]"], T4, ("duration", 1e-8)),
    # from rest (the suite seeds HB points): at 500 rad/s, inside the bistable band, the run
    # from rest lands on either orbit; 400 rad/s is below the band
    ("seeding", "validation/seeding/jeffcott_seed.toml", "disk.x",
     ["speed.omega=400", "output.interval=5e-5"], T4, ("duration", 1e-8)),
    ("liner_frozen", "validation/liner/frozen_liner.toml", "disk.x", [], T4, ("duration", 1e-8)),
    ("liner_segment", "validation/liner_segment/segment.toml", "disk.x", [],
     [1e-3, 1e-4, 1e-5], ("duration", 1e-7)),
    ("liner_lobes", "validation/liner_lobes/lobes.toml", "tip.x",
     ["timedomain.duration=0.4"], T4, ("duration", 1e-8)),
    ("tip_contact", "validation/tip_contact/oval_casing.toml", "b1le.y",
     ["timedomain.duration=0.5"], T4, ("duration", 1e-8)),
    # blade A's CI sweep (test_paper_blade.cpp) cut to 0.1 s: per unit step the rung blade
    # modes cost 8x-60x, so only 1e-2 .. 1e-3
    ("paper_blade_a", "data/paper/paper_blade_a.toml", "c50.y",
     ["speed.from_omega=575", "speed.to_omega=605", "speed.rate=0.05",
      "timedomain.duration=0.1"], [1e-2, 1e-3], (0, 1e-8)),
    # to 1.0 s: blade 1 rides the ramp (0.4 .. 0.8 s), drops off and rings for 0.2 s
    ("paper_rotor12_ramp", "data/paper/paper_rotor12_ramp.toml", "b01le.y",
     ["timedomain.duration=1.0", "output.fft_channels=[\"b01le.y\"]", "output.fft_start=0.85",
      "output.fft_end=1.0"],
     [1e-2, 1e-3], (0, 1e-7)),
]


def run(rubtm, root, case, channel, sets, out):
    """Runs rubtm; returns (t, x, steps, cpu_s)."""
    args = [rubtm, os.path.join(root, case), "-q", "-o", out,
            "--set", "output.channels=[\"%s\"]" % channel]
    for s in sets:
        args += ["--set", s]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run(args, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if done.returncode != 0:
        raise RuntimeError("rubtm failed (%d): %s\n%s" % (done.returncode, " ".join(args),
                                                          done.stderr))
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out, "history.csv")) as f:
        header = f.readline().strip().split(",")
    h = np.loadtxt(os.path.join(out, "history.csv"), delimiter=",", skiprows=1,
                   usecols=(header.index("t"), header.index(channel)))
    return h[:, 0], h[:, 1], summary["steps"], cpu


def errors(t, x, t_ref, ref):
    n = min(len(x), len(ref))
    if np.max(np.abs(t[:n] - t_ref[:n])) > 1e-9 * max(1.0, t_ref[n - 1]):
        raise RuntimeError("the runs' output rows are not on the same times")
    p = np.max(np.abs(ref[:n]))
    return abs(np.max(np.abs(x[:n])) - p) / p, np.max(np.abs(x[:n] - ref[:n])) / p


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    rubtm, root = argv[1], argv[2]
    names, tol_override = [], None
    rest = argv[3:]
    while rest:
        a = rest.pop(0)
        if a == "--tol":
            tol_override = [float(v) for v in rest.pop(0).split(",")]
        else:
            names.append(a)
    cases = [c for c in CASES if not names or c[0] in names]
    print("bench_validation_precision: the default error control (error_time \"duration\", the "
          "case's dt_max) against a tight reference at dt_max / 4")
    print("%-19s %8s %9s %8s %10s %11s %9s %7s" % ("case", "tol", "steps", "CPU s", "peak err",
                                                      "hist err", "err/tol", "ratio"))
    failures = 0
    verdicts = []
    with tempfile.TemporaryDirectory(prefix="bench_vp_") as tmp:
        for name, case, channel, sets, tols, (ref_et, ref_tol) in cases:
            try:
                # the case's dt_max and duration, after the suite-like overrides
                chk = subprocess.run([rubtm, os.path.join(root, case), "--check"] +
                                     sum((["--set", s] for s in sets), []),
                                     capture_output=True, text=True, check=True)
                resolved = tomllib.loads(chk.stdout)["timedomain"]
                dt_max, duration = float(resolved["dt_max"]), float(resolved["duration"])
                et = lambda v: "timedomain.error_time=" + ('\"duration\"' if v == "duration" else str(v))
                ref_sets = sets + [et(ref_et), "timedomain.tolerance=%g" % ref_tol,
                                   "timedomain.dt_max=%.17g" % (dt_max / 4)]
                t_ref, ref, ref_steps, ref_cpu = run(rubtm, root, case, channel, ref_sets,
                                                 os.path.join(tmp, name + "_ref"))
                # The check: 10x the tolerance at dt_max / 2; for a reference per run, the
                # error per step at 1e-12 (another control on the other ladder), so that the
                # two do not share the per-run control's own error.
                chk_et, chk_tol = (0, 1e-12) if ref_et == "duration" else (ref_et, 10 * ref_tol)
                chk_sets = sets + [et(chk_et), "timedomain.tolerance=%g" % chk_tol,
                                   "timedomain.dt_max=%.17g" % (dt_max / 2)]
                t2, ref2, _, _ = run(rubtm, root, case, channel, chk_sets,
                                    os.path.join(tmp, name + "_ref2"))
                rp, rh = errors(t2, ref2, t_ref, ref)
                print("%-19s %8s %9d %8.2f %10.1e %11.1e %9s %7s   reference (%s %g, dt_max "
                      "%.3g; error of the check run: %s)" %
                      (name, "ref", ref_steps, ref_cpu, rp, rh, "", "",
                       "per step" if ref_et == 0 else "per run", ref_tol, dt_max / 4,
                       "per step 1e-12, dt_max / 2" if ref_et == "duration" else "10x, dt_max / 2"))
                last, bad, last_limited, last_within, last_steps = None, [], False, False, 0
                last_held = False
                counted, worst = 0, 0.0
                for tol in (tol_override or tols):
                    s = sets + [et("duration"), "timedomain.tolerance=%g" % tol]
                    t, x, steps, cpu = run(rubtm, root, case, channel, s,
                                           os.path.join(tmp, "%s_%g" % (name, tol)))
                    ep, eh = errors(t, x, t_ref, ref)
                    held = steps < 1.25 * duration / dt_max
                    ratio = last / eh if last is not None and eh > 0 else None
                    # below the check run's difference the reference may be what is measured
                    limited = eh < rh
                    flag = ("   (at dt_max)" if held else "") + \
                           ("   (below the reference check)" if limited else "")
                    print("%-19s %8.0e %9d %8.2f %10.2e %11.2e %9.2f %7s%s" %
                          (name, tol, steps, cpu, ep, eh, eh / tol,
                           "%.2f" % ratio if ratio is not None else "", flag))
                    sys.stdout.flush()
                    # a decade counts when neither end is at the reference's level: it is
                    # proportional (>= 5), or at its looser end dt_max held the step with the
                    # error within that tolerance (then the error cannot fall in proportion)
                    if ratio is not None and not limited and not last_limited:
                        counted += 1
                        unmoved = steps < 1.1 * last_steps  # dt_max or the event rules
                        if not (ratio >= 5.0 or ((unmoved or last_held) and last_within)):
                            bad.append("%g: %.2f" % (tol, ratio))
                    if not limited:
                        worst = max(worst, eh / tol)
                    last, last_limited, last_within, last_steps = eh, limited, eh <= tol, steps
                    last_held = held
                verdicts.append("%-19s %s; worst error / tolerance %s" % (
                    name, "no decade above the reference's level" if counted == 0 else
                    "%d decade(s): each proportional, or its looser run held at dt_max or the "
                    "step unmoved with the error within the tolerance" % counted if not bad else
                    "NOT proportional at " + ", ".join(bad),
                    "%.2f" % worst if worst > 0 else "- (every row at the reference's level)"))
            except (RuntimeError, subprocess.CalledProcessError) as e:
                print("%-19s failed: %s" % (name, e))
                failures += 1
            sys.stdout.flush()
    print("\n".join(["verdict (decades measured against the reference):"] + verdicts))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
