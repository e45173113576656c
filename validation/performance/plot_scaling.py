#!/usr/bin/python3
"""Log-log plots of bench_scaling's CSV (issue 13 item 7) with fitted exponents:
rubtm CPU per step and rubhb CPU per point against the DOF count, rubhb CPU per
point against the number of harmonics (and rubhb's CPU per corrector iteration,
since the iterations per point differ between sizes). The exponent is the least-squares slope of
log(cost) on log(size) over the sizes >= the fit's lower bound (the fixed costs
of small problems left out: DOFs >= 300, H >= 3), printed with the slope over all.

Usage: plot_scaling.py SCALING_CSV [PNG (default docs/scaling.png)]
"""

import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def slope(x, y):
    return float(np.polyfit(np.log(x), np.log(y), 1)[0]) if len(x) >= 2 else float("nan")


def main():
    path = sys.argv[1]
    png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "..", "docs",
                                                              "scaling.png")
    rows = list(csv.DictReader(open(path)))
    panels = [("rubtm", "dofs", 300, "rubtm: CPU per step", "DOFs", 1e6, "us"),
              ("rubhb", "dofs", 300, "rubhb (H = 5): CPU per point", "DOFs", 1e3, "ms"),
              ("rubhb_harmonics", "harmonics", 3, "rubhb (1,000 DOFs): CPU per point",
               "harmonics H", 1e3, "ms")]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for ax, (solver, key, low, title, xlabel, scale, unit) in zip(axes, panels):
        rs = [r for r in rows if r["solver"] == solver and float(r["per_unit_s"]) > 0]
        x = np.array([float(r[key]) for r in rs])
        y = np.array([float(r["per_unit_s"]) for r in rs]) * scale
        if len(x) == 0:
            continue
        sel = x >= low
        p_fit, p_all = slope(x[sel], y[sel]), slope(x, y)
        ax.loglog(x, y, "ko-")
        if sel.sum() >= 2:
            c = np.polyfit(np.log(x[sel]), np.log(y[sel]), 1)
            xs = np.array([x[sel].min(), x[sel].max()])
            ax.loglog(xs, np.exp(np.polyval(c, np.log(xs))), "r--",
                      label=f"fit ({key} >= {low}): exponent {p_fit:.2f}")
            ax.legend(fontsize=8)
        if solver.startswith("rubhb"):
            # Per corrector iteration (the iterations per point differ between sizes).
            yi = y / np.array([float(r["extra"]) for r in rs])
            pi_fit = slope(x[sel], yi[sel])
            ax.loglog(x, yi, "bs:", label=f"per corrector iteration: exponent {pi_fit:.2f}")
            ax.legend(fontsize=8)
            print(f"{title} per corrector iteration: exponent {pi_fit:.2f} ({key} >= {low}); "
                  + ", ".join(f"{int(a)}: {b:.3g} {unit}" for a, b in zip(x, yi)))
        ax.set_title(title, fontsize=10)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(unit)
        ax.grid(True, which="both", alpha=0.3)
        print(f"{title}: exponent {p_fit:.2f} ({key} >= {low}), {p_all:.2f} over all; "
              + ", ".join(f"{int(a)}: {b:.3g} {unit}" for a, b in zip(x, y)))
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print("wrote", png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
