#!/usr/bin/python3
"""studyplot: plots of a rubstudy study.csv (issue 14 item 2).

Usage:
    scripts/studyplot.py STUDY_DIR_OR_CSV [--out PLOTDIR] [--metrics a,b] [--x KEY] [--y KEY]

For every metric column of study.csv (the columns between the parameters and
exit_status), one PNG in PLOTDIR (default: the study folder's plots/):
  one parameter (or --x):   metric against the parameter, one line per value of
                            the other parameters when there are two or more;
  two parameters (--x, --y, or the first two): a map, the metric as colour over
                            the two parameters (cases marked; failed cases as x).
Failed cases (exit_status != 0) are drawn as red crosses at the bottom of the
axes. Only the standard library and Debian's python3-matplotlib are used.
"""

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(s):
    try:
        x = float(s)
        return x if math.isfinite(x) else None
    except ValueError:
        return None


def read_study(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    status = header.index("exit_status")
    return header, body, status


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study")
    ap.add_argument("--out")
    ap.add_argument("--metrics")
    ap.add_argument("--x")
    ap.add_argument("--y")
    a = ap.parse_args()
    path = os.path.join(a.study, "study.csv") if os.path.isdir(a.study) else a.study
    header, body, status = read_study(path)
    # case, parameters (dotted case keys), metrics (names without dots), exit_status, ...
    first_metric = 1
    while first_metric < status and "." in header[first_metric]:
        first_metric += 1
    params = header[1:first_metric]
    metrics = header[first_metric:status]
    if a.metrics:
        metrics = [m for m in a.metrics.split(",") if m in header]
    if not params:
        sys.exit("studyplot: no parameter columns in " + path)
    x = a.x or params[0]
    y = a.y or (params[1] if len(params) > 1 and not a.x else None)
    out = a.out or os.path.join(os.path.dirname(os.path.abspath(path)), "plots")
    os.makedirs(out, exist_ok=True)
    ix = header.index(x)
    iy = header.index(y) if y else None
    ok = [r for r in body if r[status] == "0"]
    bad = [r for r in body if r[status] != "0"]
    for m in metrics:
        im = header.index(m)
        fig, ax = plt.subplots(figsize=(6.4, 4.8))
        if iy is None:
            others = [i for i in range(1, first_metric) if i != ix]
            groups = {}
            for r in ok:
                groups.setdefault(tuple(r[i] for i in others), []).append(r)
            for key, rs in sorted(groups.items()):
                pts = sorted((number(r[ix]), number(r[im])) for r in rs if number(r[ix]) is not None)
                label = ", ".join(f"{header[i]} = {v}" for i, v in zip(others, key)) or None
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=label)
            if len(groups) > 1:
                ax.legend(fontsize="small")
            ax.set_xlabel(x)
            ax.set_ylabel(m)
        else:
            pts = [(number(r[ix]), number(r[iy]), number(r[im])) for r in ok]
            pts = [p for p in pts if None not in p]
            if pts:
                sc = ax.scatter([p[0] for p in pts], [p[1] for p in pts], c=[p[2] for p in pts],
                                s=400, marker="s", cmap="viridis")
                if len(pts) >= 3:
                    try:
                        ax.tricontourf([p[0] for p in pts], [p[1] for p in pts], [p[2] for p in pts],
                                       levels=12, cmap="viridis", alpha=0.5)
                    except (ValueError, RuntimeError):
                        pass  # collinear cases: the squares alone
                fig.colorbar(sc, ax=ax, label=m)
            ax.set_xlabel(x)
            ax.set_ylabel(y)
        for r in bad:
            bx = number(r[ix])
            by = number(r[iy]) if iy is not None else None
            if bx is None:
                continue
            ax.plot([bx], [by if by is not None else ax.get_ylim()[0]], "rx", ms=10)
        ax.set_title(f"{m} ({len(ok)} cases, {len(bad)} failed)")
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        name = "".join(c if c.isalnum() or c in "-_." else "_" for c in m)
        fig.savefig(os.path.join(out, name + ".png"), dpi=100)
        plt.close(fig)
        print(os.path.join(out, name + ".png"))


if __name__ == "__main__":
    main()
