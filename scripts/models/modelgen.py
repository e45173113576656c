"""Shared steps of the model generators in scripts/models/ (make_blade.py,
make_bladed_disk.py, make_rotor37.py): meshing with gmsh, CalculiX decks, running
rubcms, and the model README written from rubcms's report.json.

Only the Python standard library (and numpy where a generator needs it); gmsh and
ccx are Debian's (scripts/install-deps.sh installs them).
"""

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STEEL = {"E": 210000.0, "nu": 0.3, "rho": 7.8e-9}  # N/mm^2, -, t/mm^3


def fail(message):
    print(f"{os.path.basename(sys.argv[0])}: error: {message}", file=sys.stderr)
    sys.exit(2)


def need(tool):
    path = shutil.which(tool)
    if not path:
        fail(f"'{tool}' not found: install it (scripts/install-deps.sh installs gmsh and calculix-ccx)")
    return path


def default_rubcms():
    for candidate in (os.path.join(ROOT, "build", "apps", "rubcms", "rubcms"), shutil.which("rubcms")):
        if candidate and os.path.exists(candidate):
            return candidate
    return os.path.join(ROOT, "build", "apps", "rubcms", "rubcms")


def work_folder(given, name):
    if given:
        os.makedirs(given, exist_ok=True)
        return given
    return tempfile.mkdtemp(prefix=f"rub-{name}-")


def run(cmd, cwd=None, log=None, quiet=False):
    """Runs cmd; on failure prints its output and exits 1."""
    if not quiet:
        print("+ " + " ".join(str(c) for c in cmd), flush=True)
    p = subprocess.run([str(c) for c in cmd], cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if log:
        with open(log, "w") as f:
            f.write(p.stdout)
    if p.returncode != 0:
        sys.stderr.write(p.stdout[-4000:])
        print(f"command failed (exit {p.returncode}): {' '.join(str(c) for c in cmd)}", file=sys.stderr)
        sys.exit(1)
    return p.stdout


def gmsh(geo, out_inp, numbers, log=None):
    """Meshes a .geo (3-D, second order) into a CalculiX .inp, with -setnumber overrides."""
    cmd = [need("gmsh"), geo, "-3", "-format", "inp", "-o", out_inp]
    for k, v in numbers.items():
        cmd += ["-setnumber", k, repr(float(v))]
    out = run(cmd, log=log, quiet=True)
    errors = [l for l in out.splitlines() if l.startswith("Error")]
    if errors:
        fail(f"gmsh {geo}: " + "; ".join(errors[:5]))


def read_gmsh_inp(path):
    """Nodes {id: (x, y, z)}, the C3D10 elements [(id, [nodes])] and the node sets
    {name: [ids]} of a gmsh .inp. Other element blocks (the 2-D ones of physical
    surfaces) are dropped: ccx cannot take them (*ERROR in gen3delem)."""
    nodes, elements, nsets = {}, [], {}
    mode, name = None, None
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s:
                continue
            if s.startswith("*"):
                u = s.upper().replace(" ", "")
                mode = None
                if u.startswith("*NODE"):
                    mode = "node"
                elif u.startswith("*ELEMENT") and "TYPE=C3D10" in u:
                    mode = "elem"
                elif u.startswith("*NSET"):
                    mode = "nset"
                    name = s.split("=")[1].split(",")[0].strip()
                    nsets[name] = []
                continue
            fields = [x for x in s.split(",") if x.strip()]
            if mode == "node":
                nodes[int(fields[0])] = tuple(float(x) for x in fields[1:4])
            elif mode == "elem":
                elements.append((int(fields[0]), [int(x) for x in fields[1:]]))
            elif mode == "nset":
                nsets[name] += [int(x) for x in fields]
    return nodes, elements, nsets


def write_mesh(path, nodes, elements, nsets, elset="EALL"):
    """Writes *NODE, one C3D10 *ELEMENT block (ELSET elset) and the *NSETs."""
    with open(path, "w") as f:
        f.write("*NODE, NSET=NALL\n")
        for i in sorted(nodes):
            x, y, z = nodes[i]
            f.write(f"{i}, {x:.13g}, {y:.13g}, {z:.13g}\n")  # ccx reads at most 20 characters a field
        f.write(f"*ELEMENT, TYPE=C3D10, ELSET={elset}\n")
        for e, c in elements:
            f.write(f"{e}, " + ", ".join(str(n) for n in c) + "\n")
        for name, ids in nsets.items():
            if not ids:
                continue
            f.write(f"*NSET, NSET={name}\n")
            for k in range(0, len(ids), 12):
                f.write(", ".join(str(i) for i in ids[k:k + 12]) + "\n")


def write_deck(path, mesh_file, clamped_set, heading, elset="EALL", material=STEEL):
    """A CalculiX deck: the mesh, the clamped set, steel, a solid section (mm, t, s, N)."""
    with open(path, "w") as f:
        f.write(f"*HEADING\n{heading}\n")
        f.write(f"** units: mm, t, s, N\n*INCLUDE, INPUT={mesh_file}\n")
        f.write(f"*BOUNDARY\n{clamped_set}, 1, 3\n")
        f.write(f"*MATERIAL, NAME=STEEL\n*ELASTIC\n{material['E']}, {material['nu']}\n")
        f.write(f"*DENSITY\n{material['rho']}\n")
        f.write(f"*SOLID SECTION, ELSET={elset}, MATERIAL=STEEL\n")


def rubcms(exe, deck, out, boundary, modes, extra=(), cwd=None):
    cmd = [exe, deck, "--units", "mm", "--modes", str(modes), "-o", out]
    for b in boundary:
        cmd += ["--boundary", b]
    cmd += list(extra)
    print(run(cmd, cwd=cwd).strip())
    with open(os.path.join(out, "report.json")) as f:
        return json.load(f)


def fmt(x, digits=6):
    return f"{x:.{digits}g}"


def frequency_table(report, count=None, full_key="full_hz", red_key="reduced_hz"):
    full, red = report[full_key], report[red_key]
    n = min(len(full), len(red)) if count is None else min(count, len(full), len(red))
    rows = ["| mode | full (Hz) | reduced (Hz) | relative error |", "|---|---|---|---|"]
    for i in range(n):
        rows.append(f"| {i + 1} | {full[i]:.4f} | {red[i]:.4f} | {(red[i] - full[i]) / full[i]:.2e} |")
    return "\n".join(rows)


def node_table(report):
    rows = ["| node | partition | x (m) | y (m) | z (m) | radius (m) | angle (deg) | axial (m) |",
            "|---|---|---|---|---|---|---|---|"]
    for b in report["boundary_nodes"]:
        rows.append(f"| `{b['name']}` | {b['partition']} | {b['x']:.6f} | {b['y']:.6f} | {b['z']:.6f} | "
                    f"{b['radius']:.6f} | {b['angle_deg']:.4f} | {b['axial']:.6f} |")
    return "\n".join(rows)


def speed_section(report):
    s = report.get("speed")
    if not s:
        return ""
    w1 = s["omega1"]
    lines = [f"## Two speeds: K.mtx at rest, K1.mtx at {w1:g} rad/s ({w1 * 60 / (2 * math.pi):.0f} rpm)", "",
             "K1.mtx carries the centrifugal stiffening at the top speed, projected on the same Craig-Bampton "
             "basis as K.mtx (the basis at rest), so the case file's square-law speed interpolation "
             "K(W) = K0 + (W^2 - W0^2)/(W1^2 - W0^2) (K1 - K0) stays in one set of coordinates "
             "(`stiffness1 = \"K1.mtx\"`, `omega0 = 0`, `omega1 = " + f"{w1:g}" + "` in `[model]`, see "
             "model.toml). How it is made: CalculiX prestresses the model (`*STATIC`, NLGEOM, `CENTRIF` about "
             "the z axis) and writes the perturbation stiffness K_speed; that stiffness is about the deformed "
             f"mesh (largest static deflection {s['max_static_deflection'] * 1000:.2f} mm), whose elements are "
             "rotated, and rotated stiffnesses cannot be interpolated entry by entry (done naively the square "
             "law misses by tens of per cent). So rubcms also has ccx write the unstressed stiffness K_moved of "
             "the mesh moved to the deformed coordinates and keeps what speed adds: "
             "K1 = K0 + (K_speed - K_moved), the stress stiffening and spin softening about the undeformed "
             "mesh. The mass does not change with speed (largest relative change of M in ccx's prestressed "
             f"step: {s['mass_change_at_speed']:.1e}).", "",
             f"At {w1:g} rad/s: ccx's prestressed model, the full K1 and the reduced K1.mtx:", "",
             "| mode | ccx at speed (Hz) | full K1 (Hz) | reduced K1 (Hz) | reduced vs ccx |", "|---|---|---|---|---|"]
    for i in range(min(10, len(s["ccx_full_hz_1"]))):
        a, b, r = s["ccx_full_hz_1"][i], s["full_hz_1"][i], s["reduced_hz_1"][i]
        lines.append(f"| {i + 1} | {a:.4f} | {b:.4f} | {r:.4f} | {(r - a) / a:.2e} |")
    lines += ["", f"Worst of the lowest {len(s['ccx_full_hz_1'])}: full K1 against ccx {s['full_error_1']:.2e}, "
              f"reduced against ccx {s['max_relative_error_1']:.2e}.", ""]
    c = s.get("check")
    if c:
        lines += [f"Check at a middle speed, {c['omega']:g} rad/s (square-law weight {c['square_law_weight']:.4f}): "
                  "the square law on the reduced model against a CalculiX run prestressed at that speed. "
                  "`law (full)` applies the law to the full FE matrices, which separates the law's error from "
                  "the reduction's.", "",
                  "| mode | ccx at this speed (Hz) | law (full) (Hz) | law (reduced) (Hz) | reduced law vs ccx |",
                  "|---|---|---|---|---|"]
        for i in range(min(10, len(c["ccx_full_hz"]))):
            a, b, r = c["ccx_full_hz"][i], c["square_law_full_hz"][i], c["square_law_reduced_hz"][i]
            lines.append(f"| {i + 1} | {a:.4f} | {b:.4f} | {r:.4f} | {(r - a) / a:.2e} |")
        lines += ["", f"Worst of the lowest {len(c['ccx_full_hz'])}: the law on the full model "
                  f"{c['law_error_full']:.2e}, the reduced law {c['max_relative_error']:.2e}.", ""]
    return "\n".join(lines)


def write_model_toml(out, report):
    s = report.get("speed")
    with open(os.path.join(out, "model.toml"), "w") as f:
        f.write("# The [model] table of a case that uses this model (paths relative to this folder:\n"
                "# copy it into a case file and adjust them).\n[model]\n"
                'mass = "M.mtx"\nstiffness = "K.mtx"\ndofs = "dofs.csv"\n')
        if s:
            f.write(f'stiffness1 = "K1.mtx"     # at omega1, centrifugal stiffening\n'
                    f'omega0 = 0.0\nomega1 = {s["omega1"]:g}            # rad/s\n')


def timing_line(report):
    t, c = report["timings_s"], report["cpu_s"]
    parts = [f"reduction {t['reduction']:.2f} s wall / {c['reduction']:.2f} s CPU"]
    if "ccx" in t:
        parts.append(f"ccx matrix storage {t['ccx']:.1f} s")
    parts.append(f"whole rubcms run {t['total']:.1f} s wall / {c['total']:.1f} s CPU (the 2-core machine was shared), "
                 f"peak memory {report['peak_rss_mb']:.0f} MB")
    return "; ".join(parts)
