#!/usr/bin/python3
"""Draws a rubcms result: the full model's and the reduced model's lowest frequencies and
their relative error, from OUTDIR/report.json into OUTDIR/plots/frequencies.png.

    scripts/models/plot_cms.py OUTDIR      (rubcms --plot runs it)
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = sys.argv[1]
    with open(os.path.join(out, "report.json")) as f:
        r = json.load(f)
    full, red = r["full_hz"], r["reduced_hz"]
    n = min(len(full), len(red))
    modes = list(range(1, n + 1))
    fig, (a, b) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    a.plot(modes, full[:n], "o", label=f"full FE model ({r['full_dofs']} DOFs)")
    a.plot(modes, red[:n], "x", label=f"reduced ({r['reduced_dofs']} DOFs: {r['boundary_dofs']} boundary + {r['modes']} modes)")
    a.set_ylabel("frequency (Hz)")
    a.legend()
    a.grid(True, alpha=0.3)
    b.semilogy(modes, [max(abs(y - x) / x, 1e-16) for x, y in zip(full[:n], red[:n])], "s-")
    b.set_xlabel("mode")
    b.set_ylabel("relative error, reduced vs full")
    b.grid(True, which="both", alpha=0.3)
    fig.suptitle("rubcms: Craig-Bampton reduction")
    fig.tight_layout()
    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    path = os.path.join(out, "plots", "frequencies.png")
    fig.savefig(path, dpi=110)
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
