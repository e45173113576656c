#!/usr/bin/env python3
"""Plots of the liner validation suites (validation/liner_segment, validation/liner_lobes).

    plot_liner.py segment PASSES_CSV WEAR_CSV V T_PASS P_STEADY OUT_PNG
    plot_liner.py lobes OUT_PNG TITLE WEAR_CSV:LABEL [WEAR_CSV:LABEL ...]

segment: the per-pass peak load and cut of each run (PASSES_CSV: run, t, blade, load,
cut) against the closed forms D^-1(v T_pass) and v T_pass, and the wear under the
segment's flat part (WEAR_CSV) against v t. lobes: the final wear map of each run as a
polar plot (wear exaggerated), one panel per run.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def wear_snapshots(path):
    snaps = {}
    for r in rows(path):
        snaps.setdefault(float(r["t"]), []).append((float(r["angle"]), float(r["wear"])))
    return snaps


def segment(passes_csv, wear_csv, v, t_pass, p_steady, out):
    passes = rows(passes_csv)
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    for run, marker in (("0", "o"), ("1", "x")):
        sel = [r for r in passes if r["run"].split(".")[0] == run]
        if not sel:
            continue
        t = [float(r["t"]) for r in sel]
        label = "k_b = 1e7 N/m" if run == "0" else "k_b = 4e6 N/m"
        ax[0].plot(t, [float(r["load"]) for r in sel], marker, ms=4, label=label)
        ax[1].plot(t, [1e6 * float(r["cut"]) for r in sel], marker, ms=4, label=label)
    for a, y, name in ((ax[0], p_steady, "D^-1(v T_pass)"), (ax[1], 1e6 * v * t_pass, "v T_pass")):
        a.axhline(y, color="k", lw=0.8, ls="--", label=name)
        a.set_xlabel("t (s)")
        a.legend(fontsize=8)
    ax[0].set_ylabel("peak load per pass on the flat part (N)")
    ax[1].set_ylabel("peak cut per pass (um)")
    snaps = wear_snapshots(wear_csv)
    ts = sorted(snaps)
    mid = []
    for t in ts:
        flat = [w for a, w in snaps[t] if abs(math.remainder(a - 1.0, 2 * math.pi)) < 0.2]
        mid.append(1e6 * sum(flat) / len(flat) if flat else 0.0)
    ax[2].plot(ts, mid, "o-", ms=4, label="mean wear, flat part (k_b = 1e7)")
    if len(ts) > 1:
        t1 = ts[-1]
        ax[2].plot(ts, [mid[-1] + 1e6 * v * (t - t1) for t in ts], "k--", lw=0.8,
                   label="slope v")
    ax[2].set_xlabel("t (s)")
    ax[2].set_ylabel("wear (um)")
    ax[2].legend(fontsize=8)
    fig.suptitle("Advancing segment through a liner: the PHYSICS.md section 6 steady state")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def lobes(out, title, runs):
    fig, ax = plt.subplots(1, len(runs), subplot_kw={"projection": "polar"},
                           figsize=(4.5 * len(runs), 4.8))
    if len(runs) == 1:
        ax = [ax]
    for a, spec in zip(ax, runs):
        path, label = spec.split(":", 1)
        snaps = wear_snapshots(path)
        last = sorted(snaps[max(snaps)])
        peak = max(w for _, w in last) or 1.0
        ang = [x for x, _ in last] + [last[0][0]]
        r = [1.0 + 0.5 * w / peak for _, w in last] + [1.0 + 0.5 * last[0][1] / peak]
        a.plot(ang, r, lw=1.2)
        a.plot(ang, [1.0] * len(ang), "k:", lw=0.6)
        a.set_rticks([])
        a.set_title(label, fontsize=9)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) >= 8 and sys.argv[1] == "segment":
        segment(sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5]),
                float(sys.argv[6]), sys.argv[7])
    elif len(sys.argv) >= 5 and sys.argv[1] == "lobes":
        lobes(sys.argv[2], sys.argv[3], sys.argv[4:])
    else:
        sys.exit(__doc__)
