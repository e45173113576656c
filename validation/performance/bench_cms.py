#!/usr/bin/python3
"""Craig-Bampton reduction benchmark: time and peak memory of the reduction of the
committed models' FE meshes (blade A, the 12-blade disk) at growing mesh density and of
NASA rotor 37, against the reference run -- the same number of lowest modes of the full
model by the toolkit's modal_analysis (Eigen SimplicialLDLT + Spectra) -- side by side.

Meshes by gmsh, matrices by ccx (matrix storage), then one bench_cms process per model
and phase, so that each peak memory is that model's. Prints a table; asserts nothing.

    validation/performance/bench_cms.py --bench build/validation/performance/bench_cms
"""

import argparse
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "scripts", "models"))
import make_blade  # noqa: E402
import make_bladed_disk  # noqa: E402
import modelgen as mg  # noqa: E402

ROTOR37_TIP = [188, 190, 192, 194, 196, 198, 200, 203, 253, 255, 257, 259, 261, 263, 265, 267]


def rotor37_deck():
    for base in (os.environ.get("RUB_SHARED_DATA"), os.path.join(ROOT, "..", "shared", "data"), "/work/shared/data"):
        if base and os.path.exists(os.path.join(base, "rotor37", "blade.inp")):
            return os.path.abspath(os.path.join(base, "rotor37", "blade.inp"))
    return None


def ccx_matrices(deck, work):
    """Runs ccx on the deck's model lines with a matrix-storage step; returns the job path."""
    os.makedirs(work, exist_ok=True)
    lines = []
    folder = os.path.dirname(os.path.abspath(deck))
    with open(deck) as f:
        for line in f:
            if line.strip().upper().startswith("*STEP"):
                break
            if line.strip().upper().startswith("*INCLUDE"):
                name = line.split("=", 1)[1].strip()
                link = os.path.join(work, os.path.basename(name))
                if not os.path.exists(link):
                    os.symlink(os.path.join(folder, name), link)
                line = f"*INCLUDE, INPUT={os.path.basename(name)}\n"
            lines.append(line)
    with open(os.path.join(work, "job.inp"), "w") as f:
        f.write("".join(lines) + "*STEP\n*FREQUENCY, SOLVER=MATRIXSTORAGE\n*END STEP\n")
    mg.run([mg.need("ccx"), "-i", "job"], cwd=work, log=os.path.join(work, "ccx.log"), quiet=True)
    return os.path.join(work, "job")


def bench(exe, job, nodes, modes, reference):
    cmd = [exe, job, ",".join(str(n) for n in nodes), str(modes)] + (["reference"] if reference else [])
    out = subprocess.run(cmd, stdout=subprocess.PIPE, text=True, check=True).stdout.split()
    return {out[i]: float(out[i + 1]) for i in range(0, len(out) - 1, 2)}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--bench", required=True, help="the bench_cms executable")
    p.add_argument("--work", required=True, help="folder for meshes and ccx jobs (kept: reruns skip ccx)")
    p.add_argument("--quick", action="store_true", help="the committed mesh sizes only")
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    cases = []  # (name, job, boundary node ids, modes)
    for hs in ([3.0] if args.quick else [3.0, 2.0, 1.5]):
        w = os.path.join(args.work, f"blade_hs{hs:g}")
        os.makedirs(w, exist_ok=True)
        deck, _, _, sets = make_blade.blade_deck("A", hs, w)
        job = os.path.join(w, "ccx", "job")
        if not os.path.exists(job + ".sti"):
            job = ccx_matrices(deck, os.path.join(w, "ccx"))
        cases.append((f"blade A, h {hs:g} mm", job, [sets[t][0] for t in make_blade.TIP], 30))
    for hs, hb in ([(20, 16)] if args.quick else [(20, 16), (16, 12), (12, 8)]):
        w = os.path.join(args.work, f"disk_{hs}_{hb}")
        os.makedirs(w, exist_ok=True)
        job = os.path.join(w, "ccx", "job")
        deck = os.path.join(w, "disk.inp")
        if not os.path.exists(job + ".sti"):
            deck = make_bladed_disk.disk_deck(hs, hb, w)[0]
            job = ccx_matrices(deck, os.path.join(w, "ccx"))
        _, _, sets = mg.read_gmsh_inp(os.path.join(w, "disk_mesh.inp"))
        tips = [sets[make_bladed_disk.blade_name(k, e)][0] for k in range(12) for e in ("le", "te")]
        for m in (30, 100):
            cases.append((f"12-blade disk, h {hs}/{hb} mm, m {m}", job, tips, m))
    r37 = rotor37_deck()
    if r37:
        w = os.path.join(args.work, "rotor37")
        job = os.path.join(w, "job")
        if not os.path.exists(job + ".sti"):
            job = ccx_matrices(r37, w)
        cases.append(("NASA rotor 37", job, ROTOR37_TIP, 50))
    else:
        print("rotor 37 skipped: ../shared/data/rotor37/blade.inp not found (RUB_SHARED_DATA names its folder)")

    print("Craig-Bampton reduction (CHOLMOD + Spectra) against the reference: the same number of lowest full-model "
          "modes by modal_analysis (Eigen SimplicialLDLT + Spectra). Wall and CPU seconds; peak resident memory of "
          "the process (matrices included); one process per run.")
    head = (f"{'model':34s} {'FE DOFs':>8s} {'nnz(K)':>10s} {'m':>4s} {'reduce wall':>11s} {'CPU':>7s} {'peak MB':>8s}"
            f" {'ref wall':>9s} {'ref CPU':>8s} {'ref MB':>7s} {'ref/CB CPU':>10s}")
    print(head)
    for name, job, nodes, m in cases:
        r = bench(args.bench, job, nodes, m, False)
        ref = bench(args.bench, job, nodes, m, True)
        print(f"{name:34s} {int(r['dofs']):8d} {int(r['nonzeros']):10d} {m:4d} {r['reduce_s']:11.2f} "
              f"{r['reduce_cpu_s']:7.2f} {r['peak_mb']:8.0f} {ref['reference_s']:9.2f} {ref['reference_cpu_s']:8.2f} "
              f"{ref['peak_mb']:7.0f} {ref['reference_cpu_s'] / r['reduce_cpu_s']:10.2f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
