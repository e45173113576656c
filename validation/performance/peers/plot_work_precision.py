#!/usr/bin/python3
"""Work-precision diagram of the peer harness (issue 13 item 2): error of the peak
and of the history against CPU time for rubtm, CVODE (dense, KLU) and scipy
(Radau, BDF), from OUT/work_precision_cvode.csv (bench_peer_cvode) and
OUT/work_precision_scipy.csv (peer_scipy.py, optional), one PNG; prints each solver's CPU
time at equal accuracy and, in brackets, its ratio to rubtm's (log-log
interpolation along each solver's curve, made monotone; '-' where a solver's
runs do not reach that accuracy).

Usage: plot_work_precision.py OUT [PNG (default docs/peers_work_precision.png)]
"""

import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
STYLE = {"rubtm": ("k", "o"), "cvode_dense": ("tab:blue", "s"), "cvode_klu": ("tab:cyan", "D"),
         "scipy_radau": ("tab:red", "^"), "scipy_bdf": ("tab:orange", "v")}


def read(out):
    runs = {}
    for name in ("work_precision_cvode.csv", "work_precision_scipy.csv"):
        path = os.path.join(out, name)
        if not os.path.exists(path):
            continue
        with open(path) as f:
            for r in csv.DictReader(f):
                runs.setdefault(r["solver"], []).append(
                    (float(r["tolerance"]), float(r["cpu_s"]), float(r["err_peak"]),
                     float(r["err_history"])))
    return runs


def cpu_at(points, target):
    """CPU time at error `target` along a solver's (cpu, err) runs, log-log; None if not reached.
    The curve is made monotone first (the cheapest run reaching each error)."""
    pts = sorted(points, key=lambda p: p[0])  # by cpu
    best = []
    for cpu, err in pts:
        if err > 0 and (not best or err < best[-1][1]):
            best.append((cpu, err))
    if not best or target < best[-1][1]:
        return None
    if target >= best[0][1]:
        return best[0][0]
    for (c0, e0), (c1, e1) in zip(best, best[1:]):
        if e1 <= target <= e0:
            s = (math.log(target) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(c0) + s * (math.log(c1) - math.log(c0)))
    return None


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "..", "..", "docs",
                                                              "peers_work_precision.png")
    runs = read(out)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, col, what in ((axes[0], 2, "peak of |disk| (relative)"),
                          (axes[1], 3, "history of disk.x, disk.y (max, relative to the peak)")):
        for solver, rs in runs.items():
            color, marker = STYLE.get(solver, ("gray", "x"))
            rs = sorted(rs, key=lambda r: -r[0])
            ax.loglog([r[1] for r in rs], [max(r[col], 1e-12) for r in rs], color=color,
                      marker=marker, label=solver)
            for r in rs:
                ax.annotate(f"{r[0]:.0e}", (r[1], max(r[col], 1e-12)), fontsize=6,
                            textcoords="offset points", xytext=(3, 3), color=color)
        ax.set_xlabel("CPU time (s)")
        ax.set_ylabel("error")
        ax.set_title("error of the " + what, fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("paper rotor + centreline snub, 40 -> 68 Hz: work-precision (labels: tolerance)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print("wrote", png)
    targets = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6]
    for col, what in ((3, "history"), (2, "peak")):
        ref = [(r[1], r[col]) for r in runs.get("rubtm", [])]
        print(f"CPU time (s) at equal accuracy ({what} error), and / rubtm's:")
        print("  %-12s" % "accuracy" + "".join(f"{t:>18.0e}" for t in targets))
        for solver, rs in runs.items():
            cells = []
            for t in targets:
                a, b = cpu_at([(r[1], r[col]) for r in rs], t), cpu_at(ref, t)
                if not a:
                    cells.append(f"{'-':>18s}")
                elif solver == "rubtm" or not b:
                    cells.append(f"{a:>18.4f}")
                else:
                    cells.append(f"{a:>10.4f} ({a / b:5.2f})")
            print("  %-12s" % solver + "".join(cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
