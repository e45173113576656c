#!/usr/bin/env python3
"""Plots of the full-chord blade suites (validation/paper_blade): what OUTDIR holds.

    plot_paper_blade.py snubs|density|wear|threshold OUTDIR

snubs: the response envelope per revolution against speed for the LE, MC, TE snubs
(Fig 17); density: the envelope against speed for each density (Fig 18) and the
contact at the three points in the unstable run (Fig 19); wear: the MC and TE wear
maps at snapshots during the growth (Fig 20) and hold / decelerate; threshold: the
bisection probes of both designs (Fig 21). PNGs into OUTDIR.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def history(folder):
    with open(os.path.join(folder, "history.csv")) as f:
        r = csv.reader(f)
        head = next(r)
        cols = {h: [] for h in head}
        for row in r:
            for h, v in zip(head, row):
                cols[h].append(float(v))
    return cols


def envelope(h, ch):
    out = {}
    for th, w, t, y in zip(h["theta"], h["omega"], h["t"], h[ch]):
        k = int(math.floor(th / (2 * math.pi)))
        o = out.setdefault(k, [0.0, 0.0, 0, 0.0])
        o[0] += w
        o[1] += t
        o[2] += 1
        o[3] = max(o[3], abs(y))
    ks = sorted(out)[:-1]
    return ([out[k][0] / out[k][2] for k in ks], [out[k][1] / out[k][2] for k in ks],
            [out[k][3] for k in ks])


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=80)
    plt.close(fig)


def snubs(out):
    fig, ax = plt.subplots(figsize=(6, 3.6))
    for name in ["snub_free", "snub_LE", "snub_MC", "snub_TE"]:
        d = os.path.join(out, name)
        if not os.path.exists(d):
            continue
        w, _, a = envelope(history(d), "c50.y")
        label = "free (20 kg/m^3, MC)" if name == "snub_free" else name[5:] + " snub"
        scale = 100.0 if name == "snub_free" else 1.0
        ax.plot(w, [scale * 1e6 * x for x in a], label=label + (" x100" if scale != 1 else ""))
    ax.set_xlabel("rotor speed (rad/s)")
    ax.set_ylabel("peak tangential tip (c50.y) per rev (um)")
    ax.set_title("blade A, isolated snubs (Fig 17), 2000 kg/m^3")
    ax.legend(fontsize=8)
    save(fig, out, "paper_blade_snubs.png")


def density(out):
    fig, ax = plt.subplots(figsize=(6, 3.6))
    for rho in ["1000", "3000", "6000", "10000"]:
        d = os.path.join(out, "density_" + rho)
        if os.path.exists(d):
            w, _, a = envelope(history(d), "c50.y")
            ax.semilogy(w, [1e6 * x for x in a], label=rho + " kg/m^3")
    ax.set_xlabel("rotor speed (rad/s)")
    ax.set_ylabel("peak c50.y per rev (um)")
    ax.set_title("blade A, three snubs, high spot at MC (Fig 18)")
    ax.legend(fontsize=8)
    save(fig, out, "paper_blade_density.png")
    d = os.path.join(out, "density_10000")
    if os.path.exists(d):
        h = history(d)
        fig, ax = plt.subplots(figsize=(6, 3.6))
        for i, (ch, lab) in enumerate([("element.1:blade1.MC.cut", "MC"), ("element.2:blade1.LE.cut", "LE"),
                                        ("element.3:blade1.TE.cut", "TE")]):
            ax.plot(h["t"][::4], [1e6 * x for x in h[ch][::4]], lw=0.6, label=lab)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("cut depth (um) ~ wipeout force")
        ax.set_title("10000 kg/m^3: cut per point (Fig 19)")
        ax.legend(fontsize=8)
        save(fig, out, "paper_blade_contacts.png")


def wear(out):
    d = os.path.join(out, "density_10000")
    maps = {}
    with open(os.path.join(d, "wear.csv")) as f:
        r = csv.reader(f)
        next(r)
        for t, el, tr, cell, ang, w in r:
            maps.setdefault((el, float(t)), []).append((float(ang), float(w)))
    times = sorted({t for (_, t) in maps})
    h = history(d)
    _, tt, a = envelope(h, "c50.y")
    tpk = tt[a.index(max(a))]
    pick = [t for t in times if t <= tpk][-5:]
    fig, axs = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
    for ax, el, lab in [(axs[0], "1", "MC"), (axs[1], "3", "TE")]:
        for t in pick:
            m = sorted(maps[(el, t)])
            ax.plot([x[0] for x in m], [1e6 * x[1] for x in m], lw=0.8, label="t = %.2f s" % t)
        ax.set_ylabel(lab + " wear (um)")
    axs[0].set_title("blade A, 10000 kg/m^3: wear maps before the peak (Fig 20)")
    axs[1].set_xlabel("casing angle (rad)")
    axs[0].legend(fontsize=7, ncol=3)
    save(fig, out, "paper_blade_wear.png")
    fig, ax = plt.subplots(figsize=(6, 3.4))
    for name in ["density_10000", "hold", "decelerate"]:
        dd = os.path.join(out, name)
        if os.path.exists(dd):
            _, t, a = envelope(history(dd), "c50.y")
            ax.semilogy(t, [1e6 * x for x in a], label="sweep" if name.startswith("density") else name)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("peak c50.y per rev (um)")
    ax.set_title("growth only while the speed rises")
    ax.legend(fontsize=8)
    save(fig, out, "paper_blade_hold.png")


def threshold(out):
    f = os.path.join(out, "study", "threshold.csv")
    rows = list(csv.DictReader(open(f)))
    key = [k for k in rows[0] if k not in ("design", "probe", "peak", "max_wear_mc", "criterion_met", "exit_status",
                                           "status", "wall_time_s")][0]
    fig, ax = plt.subplots(figsize=(6, 3.4))
    for design in sorted({r["design"] for r in rows}):
        pts = sorted((float(r[key]), float(r["peak"]) if r["peak"] else float("nan")) for r in rows
                     if r["design"] == design)
        ax.semilogy([p[0] for p in pts], [1e6 * p[1] for p in pts], "o-", label=design)
    ax.set_xlabel("liner density (kg/m^3)")
    ax.set_ylabel("largest c50.y over the sweep (um)")
    ax.set_title("critical density by bisection (Fig 21)")
    ax.legend(fontsize=8)
    save(fig, out, "paper_blade_threshold.png")


if __name__ == "__main__":
    what, out = sys.argv[1], sys.argv[2]
    {"snubs": snubs, "density": density, "wear": wear, "threshold": threshold}[what](out)
