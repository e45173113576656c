#!/usr/bin/python3
"""Tolerance proportionality of rubtm on the validation suites' transient cases (issue 13 item 1).

For each case below: rubtm with the default error control (error per unit step,
error_time 0.1 s, the case's own dt_max) at tolerance T = 1e-3, 1e-4, 1e-5 (fewer where a
run is costly, stated per case), against a tight reference run: error per step
(error_time 0) at `ref_tol` with dt_max / 4. Printed per run: steps, CPU time (user + sys of
the rubtm process), the error of the named output's peak (| max|x| - max|x_ref| | / max|x_ref|)
and of its history (max over the output rows of |x - x_ref| / max|x_ref|), and the history
error's ratio per decade of tolerance. The reference's own error is estimated from a second
reference at 10 ref_tol and dt_max / 2 (its difference from the first). Windows are shortened
where a full run is costly (the `sets` of each case say how). Never asserts timings; exits
non-zero only when a run fails.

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
# (the suite-like run, shortened), tolerances, reference tolerance (per step).
CASES = [
    ("duffing", "validation/duffing/duffing.toml", "q1",
     # omega 1.2 rad/s, 30 periods, dt_max = interval = period / 256 (as the suite sets)
     ["speed.omega=1.2", "timedomain.duration=157.07963267948966",
      "timedomain.dt_max=0.020453077", "output.interval=0.020453077"],
     [1e-3, 1e-4, 1e-5], 1e-10),
    ("gap_free", "validation/gap/gap_free.toml", "q1", [], [1e-3, 1e-4, 1e-5], 1e-10),
    ("gap_forced", "validation/gap/gap_forced.toml", "q1",
     ["timedomain.duration=100"], [1e-3, 1e-4, 1e-5], 1e-10),
    ("chain3", "validation/linear/chain3.toml", "m1.x", [], [1e-3, 1e-4, 1e-5], 1e-10),
    ("jeffcott_rub", "validation/jeffcott/jeffcott_rub.toml", "disk.x", [],
     [1e-3, 1e-4, 1e-5], 1e-9),
    ("multiblade", "validation/multiblade/multiblade.toml", "disk.x",
     ["output.fft_channels=[\"disk.x\"]"],
     [1e-3, 1e-4, 1e-5], 1e-9),
    # from rest (the suite seeds HB points): at 500 rad/s, inside the bistable band, the run
    # from rest lands on either orbit; 400 rad/s is below the band
    ("seeding", "validation/seeding/jeffcott_seed.toml", "disk.x", ["speed.omega=400", "output.interval=5e-5"],
     [1e-3, 1e-4, 1e-5], 1e-9),
    ("liner_frozen", "validation/liner/frozen_liner.toml", "disk.x", [], [1e-3, 1e-4, 1e-5], 1e-9),
    ("liner_segment", "validation/liner_segment/segment.toml", "disk.x", [],
     [1e-3, 1e-4, 1e-5], 1e-9),
    ("liner_lobes", "validation/liner_lobes/lobes.toml", "tip.x",
     ["timedomain.duration=0.4"], [1e-3, 1e-4, 1e-5], 1e-8),
    ("tip_contact", "validation/tip_contact/oval_casing.toml", "b1le.y",
     ["timedomain.duration=0.5"], [1e-3, 1e-4, 1e-5], 1e-9),
    # blade A's CI sweep (test_paper_blade.cpp) cut to 0.1 s: per unit step the rung blade
    # modes cost 8x-60x, so only 1e-2 .. 1e-3
    ("paper_blade_a", "data/paper/paper_blade_a.toml", "c50.y",
     ["speed.from_omega=575", "speed.to_omega=605", "speed.rate=0.05",
      "timedomain.duration=0.1"], [1e-2, 1e-3], 1e-8),
    # to 1.0 s: blade 1 rides the ramp (0.4 .. 0.8 s), drops off and rings for 0.2 s
    ("paper_rotor12_ramp", "data/paper/paper_rotor12_ramp.toml", "b01le.y",
     ["timedomain.duration=1.0", "output.fft_channels=[\"b01le.y\"]", "output.fft_start=0.85",
      "output.fft_end=1.0"],
     [1e-2, 1e-3], 1e-7),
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
    print("bench_validation_precision: default error control (error_time 0.1 s, the case's "
          "dt_max) against error per step at ref_tol with dt_max / 4")
    print("%-19s %8s %9s %8s %10s %11s %7s" % ("case", "tol", "steps", "CPU s", "peak err",
                                                 "hist err", "ratio"))
    failures = 0
    with tempfile.TemporaryDirectory(prefix="bench_vp_") as tmp:
        for name, case, channel, sets, tols, ref_tol in cases:
            try:
                # the case's dt_max, after the suite-like overrides (the resolved case)
                chk = subprocess.run([rubtm, os.path.join(root, case), "--check"] +
                                     sum((["--set", s] for s in sets), []),
                                     capture_output=True, text=True, check=True)
                dt_max = float(tomllib.loads(chk.stdout)["timedomain"]["dt_max"])
                base = sets
                ref_sets = base + ["timedomain.error_time=0", "timedomain.tolerance=%g" % ref_tol,
                                   "timedomain.dt_max=%.17g" % (dt_max / 4)]
                t_ref, ref, ref_steps, ref_cpu = run(rubtm, root, case, channel, ref_sets,
                                                 os.path.join(tmp, name + "_ref"))
                chk_sets = base + ["timedomain.error_time=0",
                                   "timedomain.tolerance=%g" % (10 * ref_tol),
                                   "timedomain.dt_max=%.17g" % (dt_max / 2)]
                t2, ref2, _, _ = run(rubtm, root, case, channel, chk_sets,
                                    os.path.join(tmp, name + "_ref2"))
                rp, rh = errors(t2, ref2, t_ref, ref)
                print("%-19s %8s %9d %8.2f %10.1e %11.1e %7s   reference (per step %g, dt_max "
                      "%.3g; error of the check run at 10x / 2x)" %
                      (name, "ref", ref_steps, ref_cpu, rp, rh, "", ref_tol, dt_max / 4))
                last = None
                for tol in (tol_override or tols):
                    s = base + ["timedomain.error_time=0.1", "timedomain.tolerance=%g" % tol]
                    t, x, steps, cpu = run(rubtm, root, case, channel, s,
                                           os.path.join(tmp, "%s_%g" % (name, tol)))
                    ep, eh = errors(t, x, t_ref, ref)
                    ratio = "%.2f" % (last / eh) if last is not None and eh > 0 else ""
                    # below the check run's difference the reference may be what is measured
                    flag = "   (below the reference check)" if eh < rh else ""
                    print("%-19s %8.0e %9d %8.2f %10.2e %11.2e %7s%s" %
                          (name, tol, steps, cpu, ep, eh, ratio, flag))
                    sys.stdout.flush()
                    last = eh
            except (RuntimeError, subprocess.CalledProcessError) as e:
                print("%-19s failed: %s" % (name, e))
                failures += 1
            sys.stdout.flush()
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
