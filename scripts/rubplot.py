#!/usr/bin/python3
"""rubplot: turn a rubtm or rubhb output folder into PNG figures.

Usage:
    scripts/rubplot.py OUTDIR [--out PLOTDIR] [--channels a,b,...] [--title TEXT]
    scripts/rubplot.py --overlay-frf HBDIR --points TM.csv --out FILE.png [--channel LABEL]
    scripts/rubplot.py --harmonics H.csv --out FILE.png [--title TEXT]

It reads what it finds in OUTDIR (results contract v1, see ../shared/DESIGN.md):
  history.csv   -> history.png  (time histories of every channel, one panel each)
                   orbit_<node>.png for every node with both .x and .y channels
  fft.csv       -> fft.png      (amplitude spectra, log scale; --mark-hz F1,F2 draws
                                 reference frequencies, e.g. from a modal analysis)
  frf.csv       -> frf.png      (h1 and max amplitude against speed; stable points
                                 solid, unstable dashed; turning points marked
                                 from summary.json when present)
  wear.csv      -> wear_polar.png (the final wear map of every liner track around
                                 the casing) and wear_developed.png (angle against
                                 time from the snapshots, the paper's Fig 20)
  contacts.csv  -> contacts.png (contacts per revolution against time, per element,
                                 and the contact points that touched: the paper's
                                 Fig 13, secondary rubs when contacts exceed points)
and writes the PNGs into PLOTDIR (default OUTDIR/plots). Only the standard
library and Debian's python3-matplotlib are used.

The overlay form draws an HB curve with transient points on top (validation):
TM.csv has columns omega and <label>:h1 (or any column named by --column).
The harmonics form compares harmonic amplitudes of two solvers (validation):
H.csv has a column k and, per channel, <label>:hb and <label>:tm; each channel's
hb amplitudes are drawn as a line and its tm ones as markers, on a log scale.
"""

import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, plotdir, name):
    """Lays out, writes plotdir/name at 110 dpi and closes the figure; returns the path."""
    fig.tight_layout()
    path = os.path.join(plotdir, name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def read_csv(path):
    """Returns (header, columns) with columns a dict name -> list of floats;
    ([], {}) when the file does not exist."""
    if not os.path.exists(path):
        return [], {}
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    if not rows:
        return [], {}
    header = [h.strip() for h in rows[0]]
    cols = {h: [] for h in header}
    for r in rows[1:]:
        for h, v in zip(header, r):
            try:
                cols[h].append(float(v))
            except ValueError:
                cols[h].append(math.nan)
    return header, cols


def unit_of(label):
    comp = label.rsplit(".", 1)[-1] if "." in label else ""
    if label.endswith("force") or label.endswith(":force"):
        return "N"
    if comp in ("rx", "ry", "rz"):
        return "rad"
    if comp in ("x", "y", "z") or label.endswith("incursion"):
        return "m"
    return ""


def plot_history(outdir, plotdir, channels, title):
    header, cols = read_csv(os.path.join(outdir, "history.csv"))
    if "t" not in cols:
        return []
    names = [h for h in header if h not in ("t", "theta", "omega")]
    if channels:
        names = [n for n in names if n in channels]
    made = []
    if names:
        n = len(names)
        fig, axes = plt.subplots(n, 1, sharex=True, figsize=(9, 1.8 + 1.6 * n), squeeze=False)
        for ax, name in zip(axes[:, 0], names):
            ax.plot(cols["t"], cols[name], lw=0.8)
            u = unit_of(name)
            ax.set_ylabel(f"{name}\n[{u}]" if u else name, fontsize=8)
            ax.grid(alpha=0.3)
        axes[-1, 0].set_xlabel("t [s]")
        fig.suptitle(title or "time history")
        path = save(fig, plotdir, "history.png")
        made.append(path)
    nodes = sorted({h[:-2] for h in names if h.endswith(".x") and h[:-2] + ".y" in cols})
    for node in nodes:
        fig, ax = plt.subplots(figsize=(5.5, 5.5))
        ax.plot(cols[node + ".x"], cols[node + ".y"], lw=0.6)
        ax.set_aspect("equal", "datalim")
        ax.set_xlabel(f"{node}.x [m]")
        ax.set_ylabel(f"{node}.y [m]")
        ax.set_title(f"orbit of {node}")
        ax.grid(alpha=0.3)
        path = save(fig, plotdir, f"orbit_{node}.png")
        made.append(path)
    return made


def plot_fft(outdir, plotdir, channels, title, marks=()):
    header, cols = read_csv(os.path.join(outdir, "fft.csv"))
    fkey = "frequency_hz" if "frequency_hz" in cols else (header[0] if header else None)
    if not fkey:
        return []
    names = [h for h in header if h != fkey and (not channels or h in channels)]
    if not names:
        return []
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for name in names:
        amp = [max(a, 1e-300) for a in cols[name]]
        ax.semilogy(cols[fkey], amp, lw=0.8, label=name)
    for i, f in enumerate(marks):
        ax.axvline(f, color="k", lw=0.7, ls=":", label="reference frequencies" if i == 0 else None)
        ax.annotate(f"{f:.5g} Hz", (f, 1.0), xycoords=("data", "axes fraction"),
                    xytext=(2, -10), textcoords="offset points", fontsize=7, rotation=90, va="top")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("amplitude")
    ax.set_title(title or "FFT")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    path = save(fig, plotdir, "fft.png")
    return [path]


def frf_channels(header):
    return sorted({h.rsplit(":", 1)[0] for h in header if ":" in h})


def split_branches(x, y, stable):
    """Consecutive runs of equal stability, each extended by one point so lines join."""
    runs, start = [], 0
    for i in range(1, len(x) + 1):
        if i == len(x) or stable[i] != stable[start]:
            end = min(i + 1, len(x))
            runs.append((x[start:end], y[start:end], stable[start]))
            start = i
    return runs


def draw_frf(ax, cols, label, key, color):
    omega = cols["omega"]
    hz = [w / (2 * math.pi) for w in omega]
    stable = [s >= 0.5 for s in cols.get("stable", [1.0] * len(omega))]
    y = cols[f"{label}:{key}"]
    for i, (xs, ys, st) in enumerate(split_branches(hz, y, stable)):
        ax.plot(xs, ys, "-" if st else "--", color=color, lw=1.2,
                label=f"{label} {key}" if i == 0 else None)


def plot_frf(outdir, plotdir, channels, title):
    header, cols = read_csv(os.path.join(outdir, "frf.csv"))
    if "omega" not in cols or not cols["omega"]:
        return []
    labels = [c for c in frf_channels(header) if not channels or c in channels]
    turning = []
    summary = os.path.join(outdir, "summary.json")
    if os.path.exists(summary):
        with open(summary) as f:
            s = json.load(f)
        turning = [{"omega": w} for w in s.get("turning_point_omegas", []) if w is not None]
    made = []
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, label in enumerate(labels):
        c = colors[i % len(colors)]
        if f"{label}:h1" in cols:
            draw_frf(axes[0], cols, label, "h1", c)
        if f"{label}:max" in cols:
            draw_frf(axes[1], cols, label, "max", c)
    for tp in turning:
        w = tp.get("omega") if isinstance(tp, dict) else None
        if w is not None:
            for ax in axes:
                ax.axvline(w / (2 * math.pi), color="k", lw=0.6, ls=":")
    axes[0].set_ylabel("first-harmonic amplitude")
    axes[1].set_ylabel("max |q| over the period")
    for ax in axes:
        ax.set_xlabel("speed [Hz]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, title="solid: stable, dashed: unstable", title_fontsize=7)
    fig.suptitle(title or "frequency response")
    path = save(fig, plotdir, "frf.png")
    made.append(path)
    return made


def read_wear(path):
    """wear.csv (long format t,element,track,cell,angle,wear) as
    {(element, track): {t: (angles, wears)}} with cells in order."""
    if not os.path.exists(path):
        return {}
    out = {}
    with open(path, newline="") as f:
        r = csv.reader(f)
        header = next(r, None)
        if header != ["t", "element", "track", "cell", "angle", "wear"]:
            return {}
        for row in r:
            t, el, track, cell, angle, wear = row
            snaps = out.setdefault((int(el), track), {})
            snaps.setdefault(float(t), []).append((int(cell), float(angle), float(wear)))
    for snaps in out.values():
        for t, rows in snaps.items():
            rows.sort()
            snaps[t] = ([a for _, a, _ in rows], [w for _, _, w in rows])
    return out


def plot_wear(outdir, plotdir, title):
    """wear_polar.png: the final wear map of every track around the casing;
    wear_developed.png: angle against time from the snapshots (the paper's Fig 20)."""
    maps = read_wear(os.path.join(outdir, "wear.csv"))
    if not maps:
        return []
    made = []
    keys = sorted(maps)
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="polar")
    for i, key in enumerate(keys):
        t_end = max(maps[key])
        a, w = maps[key][t_end]
        um = [1e6 * x for x in w]
        ax.plot(a + a[:1], um + um[:1], lw=1.0, color=f"C{i}",
                label=f"element {key[0]} {key[1]} (t = {t_end:g} s)")
    ax.set_title(title or "liner wear map [um] around the casing")
    ax.legend(fontsize=8, loc="lower left", bbox_to_anchor=(-0.1, -0.12))
    path = save(fig, plotdir, "wear_polar.png")
    made.append(path)

    fig, axes = plt.subplots(len(keys), 1, figsize=(9, 2.6 * len(keys) + 0.6), squeeze=False)
    for ax, key in zip(axes[:, 0], keys):
        times = sorted(maps[key])
        a = maps[key][times[0]][0]
        grid = [[1e6 * x for x in maps[key][t][1]] for t in times]
        deg = [math.degrees(x) for x in a]
        if len(times) > 1:
            mesh = ax.pcolormesh(deg, times, grid, shading="nearest", cmap="viridis")
            fig.colorbar(mesh, ax=ax, label="wear [um]")
            ax.set_ylabel("t [s]")
        else:
            ax.plot(deg, grid[0], lw=0.8)
            ax.set_ylabel("wear [um]")
        ax.set_title(f"element {key[0]}, track {key[1]}", fontsize=9)
    axes[-1, 0].set_xlabel("casing angle [deg]")
    fig.suptitle(title or "developed wear map (angle against time)")
    path = save(fig, plotdir, "wear_developed.png")
    made.append(path)
    return made


def plot_contacts(outdir, plotdir, title):
    header, cols = read_csv(os.path.join(outdir, "contacts.csv"))
    if "contacts" not in header:
        return []
    fig, ax = plt.subplots(figsize=(9, 4))
    elements = sorted(set(int(e) for e in cols["element"]))
    for i, el in enumerate(elements):
        rows = [k for k, e in enumerate(cols["element"]) if int(e) == el]
        t = [0.5 * (cols["t_start"][k] + cols["t_end"][k]) for k in rows]
        ax.step(t, [cols["contacts"][k] for k in rows], where="mid", color=f"C{i}", lw=1.0,
                label=f"element {el}: contacts")
        ax.step(t, [cols["points"][k] for k in rows], where="mid", color=f"C{i}", lw=0.8,
                ls="--", label=f"element {el}: points touching")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("per revolution")
    ax.set_title(title or "contacts per revolution")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    path = save(fig, plotdir, "contacts.png")
    return [path]


def overlay(args):
    header, cols = read_csv(os.path.join(args.overlay_frf, "frf.csv"))
    label = args.channel or (frf_channels(header) or [""])[0]
    key = args.column or "h1"
    fig, ax = plt.subplots(figsize=(8, 5))
    draw_frf(ax, cols, label, key, "C0")
    for i, pts in enumerate(args.points or []):
        _, pc = read_csv(pts)
        col = f"{label}:{key}"
        if "omega" in pc and col in pc:
            ax.plot([w / (2 * math.pi) for w in pc["omega"]], pc[col], "o", ms=5,
                    mfc="none", color=f"C{i + 1}", label=os.path.basename(pts))
    ax.set_xlabel("speed [Hz]")
    ax.set_ylabel(f"{label} {key}")
    ax.set_title(args.title or "harmonic balance (line) and transients (markers)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, title="solid: stable, dashed: unstable", title_fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    plt.close(fig)
    print(args.out)
    return 0


def harmonics(args):
    header, cols = read_csv(args.harmonics)
    if "k" not in cols:
        print(f"rubplot: {args.harmonics} has no column k", file=sys.stderr)
        return 1
    labels = [h[:-3] for h in header if h.endswith(":hb") and h[:-3] + ":tm" in cols]
    fig, ax = plt.subplots(figsize=(9, 5))
    for i, label in enumerate(labels):
        k = cols["k"]
        hb = [max(v, 1e-30) for v in cols[label + ":hb"]]
        tm = [max(v, 1e-30) for v in cols[label + ":tm"]]
        ax.semilogy(k, hb, "-", color=f"C{i}", lw=1.0, label=f"{label} rubhb")
        ax.semilogy(k, tm, "o", color=f"C{i}", ms=4, mfc="none", label=f"{label} rubtm")
    ax.set_xlabel("harmonic of the rotation")
    ax.set_ylabel("amplitude [m]")
    ax.set_title(args.title or "harmonics: rubhb (lines) vs rubtm (markers)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    plt.close(fig)
    print(args.out)
    return 0


def main(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("outdir", nargs="?")
    p.add_argument("--out", help="folder for the PNGs (overlay: the PNG file)")
    p.add_argument("--channels", help="comma-separated channel labels to plot")
    p.add_argument("--title")
    p.add_argument("--mark-hz", help="comma-separated frequencies (Hz) marked on fft.png")
    p.add_argument("--overlay-frf", help="rubhb output folder to draw under transient points")
    p.add_argument("--points", action="append", help="CSV of transient points (omega, label:h1)")
    p.add_argument("--channel", help="channel label for the overlay")
    p.add_argument("--column", help="harmonic column for the overlay (h1, max, ...)")
    p.add_argument("--harmonics", help="CSV of harmonic amplitudes (k, <label>:hb, <label>:tm)")
    args = p.parse_args(argv)
    if args.harmonics:
        if not args.out:
            p.error("--harmonics needs --out FILE.png")
        return harmonics(args)
    if args.overlay_frf:
        if not args.out:
            p.error("--overlay-frf needs --out FILE.png")
        return overlay(args)
    if not args.outdir or not os.path.isdir(args.outdir):
        p.error("give an existing rubtm or rubhb output folder")
    plotdir = args.out or os.path.join(args.outdir, "plots")
    os.makedirs(plotdir, exist_ok=True)
    channels = set(args.channels.split(",")) if args.channels else None
    made = []
    made += plot_history(args.outdir, plotdir, channels, args.title)
    marks = [float(f) for f in args.mark_hz.split(",")] if args.mark_hz else []
    made += plot_fft(args.outdir, plotdir, channels, args.title, marks)
    made += plot_frf(args.outdir, plotdir, channels, args.title)
    made += plot_wear(args.outdir, plotdir, args.title)
    made += plot_contacts(args.outdir, plotdir, args.title)
    if not made:
        print(f"rubplot: nothing to plot in {args.outdir}", file=sys.stderr)
        return 1
    for m in made:
        print(m)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
