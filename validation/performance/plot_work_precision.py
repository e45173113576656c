#!/usr/bin/python3
"""The rubtm work-precision diagram (README "rubtm work-precision") from the printed output
of bench_work_precision: the history and peak errors of each tolerance against its CPU time,
the tolerances written beside the points, the reference's own error as a dotted line.

Usage: plot_work_precision.py BENCH_OUTPUT.txt [PNG (default docs/rubtm_work_precision.png)]
"""

import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    out = argv[2] if len(argv) > 2 else "docs/rubtm_work_precision.png"
    rows, ref_error, title = [], None, ""
    with open(argv[1]) as f:
        for line in f:
            m = re.match(r"bench_work_precision: (\S+), (\S+) s simulated", line)
            if m:
                title = "%s, %s s" % (m.group(1).split("/")[-1], m.group(2))
            m = re.search(r"its error about (\S+) \(history\)", line)
            if m:
                ref_error = float(m.group(1))
            p = line.split()
            if len(p) >= 8 and re.match(r"^\d\.?\d*e-\d+$", p[0]):
                rows.append((p[0], float(p[4]), float(p[5]), float(p[6])))
    if not rows:
        print("no rows in " + argv[1])
        return 1
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    cpu = [r[1] for r in rows]
    ax.loglog(cpu, [r[3] for r in rows], "o-", label="history error")
    ax.loglog(cpu, [r[2] for r in rows], "s--", label="peak error")
    for tol, c, _, h in rows:
        ax.annotate(tol, (c, h), textcoords="offset points", xytext=(4, 5), fontsize=8)
    if ref_error:
        ax.axhline(ref_error, color="grey", lw=0.8, ls=":", label="reference error (about)")
    ax.set_xlabel("CPU time, s")
    ax.set_ylabel("error of disk.x, relative to the peak")
    ax.set_title("rubtm work-precision: %s\n(default control: error_time \"duration\", "
                 "dt_max of the case)" % title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print("wrote " + out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
