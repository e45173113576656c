#!/usr/bin/python3
"""Plots of the paper's twelve-blade rotor suites (validation/paper_rotor12).

    plot_rotor12.py ramp  RUN PLOTDIR                 # Fig 10 (tip motion on the ramp), Fig 11 (FFT)
    plot_rotor12.py sweep PLOTDIR RUN_MU0 RUN_MU01    # Fig 12 (envelope vs speed), Fig 13/14
    plot_rotor12.py liner PLOTDIR RUN_NEG RUN_0 RUN_POS PSI   # Fig 15 (lean)

RUN is a rubtm output folder (history.csv, fft.csv, contacts.csv). Blade 1's
mid-chord tip motion is the mean of its b01le and b01te nodes (x radial, y
tangential, z axial: blade 1 sits at angle 0). PNGs small enough for docs/gallery.
"""
import csv
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DPI = 72
MODEL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "models",
                     "bladed_disk_102", "families.json")


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return {name: data[:, i] for i, name in enumerate(head)}


def tip(h, c):
    return 0.5 * (h["b01le." + c] + h["b01te." + c])


def envelope(h, x):
    rev = np.floor(h["theta"] / (2 * np.pi)).astype(int)
    hz, pk = [], []
    for k in range(rev.min(), rev.max()):  # the last, partial revolution left out
        m = rev == k
        hz.append(h["omega"][m].mean() / (2 * np.pi))
        pk.append(np.abs(x[m]).max())
    return np.array(hz), np.array(pk)


def save(fig, plotdir, name):
    os.makedirs(plotdir, exist_ok=True)
    path = os.path.join(plotdir, name)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print("plot_rotor12:", path)


def ramp(run, plotdir):
    h = table(os.path.join(run, "history.csv"))
    t = h["t"]
    on = h["element.1:blade1.MC.contact"] > 0.5
    win = (t > 0.45) & (t < 0.95)
    fig, ax = plt.subplots(2, 1, figsize=(6.4, 4.6), sharex=True)
    for c, lab in (("x", "radial $u_r$"), ("y", "tangential $u_t$"), ("z", "axial $u_a$")):
        ax[0].plot(t[win], 1e6 * tip(h, c)[win], label=lab)
    ax[0].set_ylabel("blade 1 MC tip (um)")
    ax[0].legend(fontsize=8)
    ax[0].set_title("Fig 10: blade tip on a casing ramp (0.25 rad/s, friction 0.2)", fontsize=9)
    ax[1].plot(t[win], 1e6 * tip(h, "x")[win], label="radial $u_r$")
    ax[1].fill_between(t[win], 0, 1, where=on[win], alpha=0.15, color="k",
                       transform=ax[1].get_xaxis_transform(), label="in contact")
    ax[1].set_ylabel("u_r (um)")
    ax[1].set_xlabel("t (s)")
    ax[1].legend(fontsize=8)
    save(fig, plotdir, "rotor12_fig10_ramp.png")

    f = table(os.path.join(run, "fft.csv"))
    fam = json.load(open(MODEL))["reduced_hz"]
    fig, ax = plt.subplots(figsize=(6.4, 3.4))
    ax.semilogy(f["frequency_hz"], f["b01le.y"], lw=0.8, label="b01le tangential")
    ax.semilogy(f["frequency_hz"], f["b01le.z"], lw=0.8, label="b01le axial")
    for key, hz in fam.items():
        if key.startswith("1,") or key.startswith("2,"):
            ax.axvline(hz, color="r" if key.startswith("1,") else "g", lw=0.5, ls=":")
    ax.set_xlim(0, 2100)
    ax.set_xlabel("frequency (Hz)  (dotted: reduced model, family 1 red, family 2 green)")
    ax.set_ylabel("amplitude (m)")
    ax.set_title("Fig 11: FFT of the free response after the ramp", fontsize=9)
    ax.legend(fontsize=8)
    save(fig, plotdir, "rotor12_fig11_fft.png")


def sweep(plotdir, run0, run1):
    fig, ax = plt.subplots(figsize=(6.4, 3.4))
    for run, lab in ((run0, "no friction"), (run1, "friction 0.1")):
        h = table(os.path.join(run, "history.csv"))
        hz, pk = envelope(h, tip(h, "y"))
        ax.semilogy(hz, 1e6 * pk, label=lab)
    ax.set_xlabel("rotor speed (rev/s)")
    ax.set_ylabel("max |u_t| per revolution (um)")
    ax.set_title("Fig 12: sweep through mode 1 at EO 6, 3.5 %/s", fontsize=9)
    ax.legend(fontsize=8)
    save(fig, plotdir, "rotor12_fig12_sweep.png")

    h = table(os.path.join(run1, "history.csv"))
    c = table(os.path.join(run1, "contacts.csv"))
    hz, _ = envelope(h, tip(h, "y"))
    _, inc = envelope(h, h["element.1:blade1.MC.incursion"])
    n = min(len(hz), len(c["contacts"]))
    fig, ax = plt.subplots(2, 1, figsize=(6.4, 4.4), sharex=True)
    ax[0].step(hz[:n], c["contacts"][:n], where="mid")
    ax[0].set_ylabel("contacts / rev")
    ax[0].set_title("Figs 13, 14: contacts per revolution and blade 1 incursion (friction 0.1)",
                    fontsize=9)
    ax[1].plot(hz, 1e6 * inc)
    ax[1].set_ylabel("max incursion (um)\n(rows every 50 us)")
    ax[1].set_xlabel("rotor speed (rev/s)")
    save(fig, plotdir, "rotor12_fig13_contacts.png")


def liner(plotdir, runs, psi):
    fig, ax = plt.subplots(figsize=(6.4, 3.4))
    psi = "%g" % float(psi)
    for run, lab in zip(runs, ("lean -" + psi, "no lean", "lean +" + psi)):
        h = table(os.path.join(run, "history.csv"))
        hz, pk = envelope(h, tip(h, "y"))
        ax.plot(hz, 1e6 * pk, label=lab + (" rad" if "lean " in lab else ""))
    ax.set_xlabel("rotor speed (rev/s)")
    ax.set_ylabel("max |u_t| per revolution (um)")
    ax.set_title("Fig 15: liner 2 mm, clearance 5 um, advancing segment; lean", fontsize=9)
    ax.legend(fontsize=8)
    save(fig, plotdir, "rotor12_fig15_lean.png")


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    if argv[1] == "ramp":
        ramp(argv[2], argv[3])
    elif argv[1] == "sweep":
        sweep(argv[2], argv[3], argv[4])
    elif argv[1] == "liner":
        liner(argv[2], argv[3:6], argv[6])
    else:
        print(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
