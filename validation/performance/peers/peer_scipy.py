#!/usr/bin/python3
"""Peer harness, scipy side (issue 13 item 2): the case of paper_rotor_snub.toml
integrated by scipy.integrate.solve_ivp with Radau and BDF, errors against the
reference that bench_peer_cvode wrote (OUT/reference.csv), written to
OUT/work_precision_scipy.csv in bench_peer_cvode's columns.

Python cannot call the C++ element library (there are no bindings), so the
physics is written here again from the same numbers: the model's M and K read
from data/models/paper_rotor (Matrix Market), Rayleigh C = 2 M + 2e-5 K, the
unbalance me (w^2 cos th + w' sin th, w^2 sin th - w' cos th) at disk, the
centreline snub to ground (clearance 1.5e-4 m, 1e7 N/m, friction 0.1 in the
fixed sense: F = -k (R - c) (n + mu t) when R > c), the ramp 40 -> 68 Hz over
2 s. The first-order system y = (q, v), y' = (v, M^-1 (p + f - C v - K q)),
with its exact Jacobian; rtol 1e-2 .. 1e-7, atol rtol x 1e-4 m on q and rtol x
0.05 m/s on v (as bench_peer_cvode). CPU time: time.thread_time() around
solve_ivp. Never asserts timings.

Usage: peer_scipy.py OUT [duration_s (default: the reference's)] [--tolerances 1e-2,1e-3]
"""

import argparse
import csv
import math
import os
import sys
import time

import numpy as np
import scipy.io
from scipy.integrate import solve_ivp

HERE = os.path.dirname(os.path.abspath(__file__))
MODEL = os.path.join(HERE, "..", "..", "..", "data", "models", "paper_rotor")
SAMPLE = 1e-4


def load_model():
    m = scipy.io.mmread(os.path.join(MODEL, "M.mtx")).toarray()
    k = scipy.io.mmread(os.path.join(MODEL, "K.mtx")).toarray()
    rows = {}
    with open(os.path.join(MODEL, "dofs.csv")) as f:
        for r in csv.DictReader(f):
            rows[r["node"] + "." + r["component"]] = int(r["index"]) - 1
    return m, k, rows["disk.x"], rows["disk.y"]


class System:
    def __init__(self):
        m, k, self.dx, self.dy = load_model()
        n = m.shape[0]
        self.n = n
        c = 2.0 * m + 2.0e-5 * k
        self.minv = np.linalg.inv(m)
        self.a_q = -self.minv @ k
        self.a_v = -self.minv @ c
        self.j_lin = np.zeros((2 * n, 2 * n))
        self.j_lin[:n, n:] = np.eye(n)
        self.j_lin[n:, :n] = self.a_q
        self.j_lin[n:, n:] = self.a_v
        self.me, self.clearance, self.stiffness, self.mu = 2.0e-4, 1.5e-4, 1.0e7, 0.1
        self.w0, self.w1, self.ramp = 2 * math.pi * 40.0, 2 * math.pi * 68.0, 2.0
        self.rhs_calls = 0
        self.jac_calls = 0

    def speed(self, t):
        if t < self.ramp:
            a = (self.w1 - self.w0) / self.ramp
            return self.w0 * t + 0.5 * a * t * t, self.w0 + a * t, a
        return (self.w0 * self.ramp + 0.5 * (self.w1 - self.w0) * self.ramp
                + self.w1 * (t - self.ramp)), self.w1, 0.0

    def force(self, t, x, y):
        """Unbalance plus snub force on (disk.x, disk.y), and the snub's 2x2 Jacobian."""
        th, w, wd = self.speed(t)
        c, s = math.cos(th), math.sin(th)
        fx = self.me * (w * w * c + wd * s)
        fy = self.me * (w * w * s - wd * c)
        jac = np.zeros((2, 2))
        r = math.hypot(x, y)
        if r > self.clearance:
            nx, ny = x / r, y / r
            tx, ty = -ny, nx
            k, mu, pen = self.stiffness, self.mu, r - self.clearance
            sgn = 1.0 if w > 0 else -1.0
            fx += -k * pen * (nx + mu * sgn * tx)
            fy += -k * pen * (ny + mu * sgn * ty)
            # d/dd of -k (R - c) (n + mu s t): n = d / R, t = Rot90 n, dn/dd = (I - n n^T) / R
            nn = np.array([[nx * nx, nx * ny], [nx * ny, ny * ny]])
            dn = (np.eye(2) - nn) / r
            rot = np.array([[0.0, -1.0], [1.0, 0.0]])
            g = np.array([nx, ny]) + mu * sgn * np.array([tx, ty])
            jac = -k * (np.outer(g, [nx, ny]) + pen * (dn + mu * sgn * rot @ dn))
        return fx, fy, jac

    def rhs(self, t, yv):
        self.rhs_calls += 1
        n = self.n
        q, v = yv[:n], yv[n:]
        fx, fy, _ = self.force(t, q[self.dx], q[self.dy])
        acc = self.a_q @ q + self.a_v @ v
        acc += self.minv[:, self.dx] * fx + self.minv[:, self.dy] * fy
        return np.concatenate((v, acc))

    def jac(self, t, yv):
        self.jac_calls += 1
        n = self.n
        _, _, j2 = self.force(t, yv[self.dx], yv[self.dy])
        j = self.j_lin.copy()
        cols = [self.dx, self.dy]
        j[n:, cols] += self.minv[:, cols] @ j2
        return j


def errors(x, y, ref):
    rx, ry = ref
    peak_ref = np.max(np.hypot(rx, ry))
    m = min(len(x), len(rx))
    peak = np.max(np.hypot(x, y))
    hist = np.max(np.hypot(x[:m] - rx[:m], y[:m] - ry[:m])) / peak_ref if m == len(rx) else 1.0
    return abs(peak - peak_ref) / peak_ref, hist


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("duration", nargs="?", type=float)
    ap.add_argument("--tolerances", default="1e-2,1e-3,1e-4,1e-5,1e-6,1e-7")
    ap.add_argument("--methods", default="Radau,BDF")
    a = ap.parse_args()
    ref_t, ref_x, ref_y = [], [], []
    with open(os.path.join(a.out, "reference.csv")) as f:
        for r in csv.DictReader(f):
            ref_t.append(float(r["t"]))
            ref_x.append(float(r["x"]))
            ref_y.append(float(r["y"]))
    duration = a.duration if a.duration else ref_t[-1]
    samples = int(round(duration / SAMPLE))
    ref = (np.array(ref_x[: samples + 1]), np.array(ref_y[: samples + 1]))
    t_eval = np.arange(samples + 1) * SAMPLE
    sysm = System()
    n = sysm.n
    rows = []
    print(f"peer_scipy: {duration:.3f} s simulated, {2 * n} states; thread CPU time")
    print(f"{'solver':12s} {'tol':>8s} {'cpu_s':>10s} {'steps':>9s} {'rhs':>9s} {'jac':>8s} "
          f"{'err_peak':>10s} {'err_hist':>10s}")
    for method in a.methods.split(","):
        for tol in [float(s) for s in a.tolerances.split(",")]:
            atol = np.concatenate((np.full(n, tol * 1e-4), np.full(n, tol * 0.05)))
            sysm.rhs_calls = sysm.jac_calls = 0
            start = time.thread_time()
            sol = solve_ivp(sysm.rhs, (0.0, t_eval[-1]), np.zeros(2 * n), method=method,
                            t_eval=t_eval, rtol=tol, atol=atol, jac=sysm.jac)
            cpu = time.thread_time() - start
            ok = sol.status == 0
            x = sol.y[sysm.dx] if ok else np.zeros(1)
            y = sol.y[sysm.dy] if ok else np.zeros(1)
            ep, eh = errors(x, y, ref) if ok else (1.0, 1.0)
            name = "scipy_" + method.lower()
            print(f"{name:12s} {tol:8.0e} {cpu:10.3f} {'-':>9s} {sol.nfev:9d} {sol.njev:8d} "
                  f"{ep:10.2e} {eh:10.2e}{'' if ok else '  failed: ' + sol.message}", flush=True)
            rows.append((name, f"{tol:.0e}", f"{cpu:.6f}", -1, sol.nfev, sol.njev, f"{ep:.6e}",
                         f"{eh:.6e}"))
    with open(os.path.join(a.out, "work_precision_scipy.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["solver", "tolerance", "cpu_s", "steps", "rhs", "jacobians", "err_peak",
                    "err_history"])
        w.writerows(rows)
    print("wrote", os.path.join(a.out, "work_precision_scipy.csv"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
