#!/usr/bin/python3
"""Generates the full-chord compressor blade models of the paper's full-chord tip rub
example, in two designs, from scratch with gmsh and CalculiX, reduced by rubcms:

  A  baseline with lean:  LEAN = 15 mm, tip thickness 3 mm   -> data/models/blade_a/
  B  redesign, less lean: LEAN = 5 mm,  tip thickness 3.4 mm -> data/models/blade_b/
     (its first frequency within 1 % of A's: "similar frequencies, reduced lean")

Each: blade.geo meshed (C3D10), root clamped, steel; Craig-Bampton onto the five tip
nodes LE, 25 %, 50 %, 75 %, TE (mid-thickness) + 30 fixed-interface modes; two speeds
(at rest and at the top speed with centrifugal stiffening) checked at a middle speed.

    scripts/models/make_blade.py                 # both designs, into data/models/
    scripts/models/make_blade.py --design A --out /tmp/a --work /tmp/a-work
"""

import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import modelgen as mg  # noqa: E402

DESIGNS = {
    "A": {"LEAN": 15.0, "TT": 3.0, "dir": "blade_a", "title": "design A: baseline, lean 15 mm"},
    "B": {"LEAN": 5.0, "TT": 3.4, "dir": "blade_b", "title": "design B: redesign, lean 5 mm"},
}
TIP = ["le", "c25", "c50", "c75", "te"]
TOP_SPEED = 1000.0   # rad/s (9,550 rpm, tip speed 300 m/s at the 0.3 m tip radius)
CHECK_SPEED = 600.0  # rad/s, near the 6-engine-order crossing of the first mode (the paper's 6 lobes)


def blade_deck(design, hs, work):
    """Meshes design A or B with element size hs (mm) into work/blade.inp; returns the
    deck, the node and element counts and the node sets."""
    d = DESIGNS[design]
    geo = os.path.join(os.path.dirname(os.path.abspath(__file__)), "blade.geo")
    raw = os.path.join(work, "gmsh.inp")
    mg.gmsh(geo, raw, {"LEAN": d["LEAN"], "TT": d["TT"], "HS": hs}, log=os.path.join(work, "gmsh.log"))
    nodes, elements, nsets = mg.read_gmsh_inp(raw)
    keep = {k: v for k, v in nsets.items() if k in TIP + ["root"]}
    mg.write_mesh(os.path.join(work, "mesh.inp"), nodes, elements, keep)
    deck = os.path.join(work, "blade.inp")
    mg.write_deck(deck, "mesh.inp", "root",
                  f"full-chord blade {d['title']} (scripts/models/make_blade.py)")
    return deck, len(nodes), len(elements), keep


def make(design, args):
    d = DESIGNS[design]
    out = os.path.abspath(args.out or os.path.join(mg.ROOT, "data", "models", d["dir"]))
    work = mg.work_folder(args.work and os.path.join(args.work, d["dir"]), d["dir"])
    deck, n_nodes, n_elements, _ = blade_deck(design, args.hs, work)
    extra = ["--modes-partition", "blade1", "--compare", "20"]
    if not args.one_speed:
        extra += ["--speed", str(TOP_SPEED), "--check-speed", str(CHECK_SPEED)]
    report = mg.rubcms(args.rubcms, deck, out, [",".join(TIP) + "@blade1"], args.modes, extra)
    mg.write_model_toml(out, report)
    write_readme(out, design, d, report, n_nodes, n_elements, args)
    return report


def write_readme(out, design, d, r, n_nodes, n_elements, args):
    other = "B" if design == "A" else "A"
    text = f"""# Full-chord compressor blade, {d['title']}

The blade of the paper's full-chord tip rub example ("an early design standard of compressor
blade aerofoil" and "the redesigned blade, which has similar frequencies, but reduced lean"),
as a Craig-Bampton reduced model written by `rubcms` from a CalculiX model. Design {other} is in
`../blade_{other.lower()}/`. Generated from scratch by

    scripts/models/make_blade.py --design {design}     # gmsh + ccx (5 runs) + rubcms: a few minutes

(the CMake target `model_blades` runs it for both designs with the built rubcms).

## Geometry and FE model (scripts/models/blade.geo)

A twisted, leaned blade lofted through 6 hexagonal sections: radial (x) from 0.200 m at the
root to 0.300 m at the tip, chord 50 mm, thickness 6 mm at the root to {d['TT']:g} mm at the tip,
stagger (chord angle from the axial z direction, towards +y) 25 deg at the root to 45 deg at the
tip, circumferential lean y = {d['LEAN']:g} mm * eta^2 (eta the span fraction). Steel (E 210 GPa,
nu 0.3, rho 7800 kg/m^3), root face clamped. Mesh: {n_elements} straight-sided C3D10
tetrahedra, {n_nodes} nodes, element size {args.hs:g} mm; {r['full_dofs']} free DOFs.

## The reduced model

- `M.mtx`, `K.mtx` (at rest), `K1.mtx` (at the top speed, below), `dofs.csv`, `model.toml`
  (the `[model]` table of a case), `report.json` (everything rubcms measured).
- Units: SI (m, kg, s, N). The FE deck is in mm, t, s, N; rubcms converted the matrices
  (K in N/m, M in kg) and the coordinates below.
- DOFs: {r['boundary_dofs']} boundary DOFs (x, y, z of the five tip nodes) then {r['modes']}
  generalised coordinates `q1`..`q{r['modes']}` (the fixed-interface modes, mass-normalised in
  kg m^2, K_qq = diag(omega_j^2)): {r['reduced_dofs']} DOFs. All are in partition `blade1`.
- Frame: the model's x is radial, y tangential, z axial (the stationary frame of DESIGN.md with
  the blade at angle 0); the tip-node displacements are in this frame.

Tip nodes (mid-thickness of the tip section, chord fractions 0, 0.25, 0.5, 0.75, 1 from the
leading edge; angle = atan2(y, x) about the rotation axis z, so a tip point's angular offset
from the blade's stacking line; axial = z):

{mg.node_table(r)}

The tip chord runs at 45 deg stagger: the trailing edge sits
{abs(r['boundary_nodes'][-1]['angle_deg'] - r['boundary_nodes'][0]['angle_deg']):.3f} deg from the leading edge in angle
and {abs(r['boundary_nodes'][-1]['axial'] - r['boundary_nodes'][0]['axial']) * 1000:.2f} mm behind it axially.

## Frequencies at rest, full FE model against the reduced model

{mg.frequency_table(r, 10)}

Worst relative error of the lowest {len(r['full_hz'])}: {r['max_relative_error']:.2e}. Static
flexibility of the tip nodes, reduced against full: {r['static_flexibility']['max_relative_error']:.1e}
(largest entry difference over the largest entry).

{mg.speed_section(r)}
## Cost

{mg.timing_line(r)}.
"""
    with open(os.path.join(out, "README.md"), "w") as f:
        f.write(text)


def check_against(folder, report):
    with open(os.path.join(folder, "report.json")) as f:
        old = json.load(f)
    bad = [f"{key}[{i}]: committed {v}, regenerated {w}"
           for key in ("full_hz", "reduced_hz")
           for i, (v, w) in enumerate(zip(old[key], report[key] + [None] * len(old[key])))
           if w is None or abs(w - v) > 1e-6 * v]
    if bad:
        print("the regenerated model does not reproduce " + folder + ":\n  " + "\n  ".join(bad[:10]), file=sys.stderr)
        return 1
    print(f"regenerated frequencies reproduce {folder}/report.json to 1e-6 ({len(old['full_hz'])} modes)")
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--design", choices=["A", "B", "both"], default="both")
    p.add_argument("--rubcms", default=mg.default_rubcms())
    p.add_argument("--out", help="output folder (one design only; default data/models/blade_a or blade_b)")
    p.add_argument("--work", help="folder for the gmsh and ccx files (default: a new temporary folder)")
    p.add_argument("--hs", type=float, default=3.0, help="element size, mm")
    p.add_argument("--modes", type=int, default=30)
    p.add_argument("--one-speed", action="store_true", help="skip the prestressed runs (no K1.mtx)")
    p.add_argument("--check", help="a committed model folder (one design): fail unless the regenerated full and "
                   "reduced frequencies reproduce its report.json to 1e-6")
    args = p.parse_args()
    if args.out and args.design == "both":
        mg.fail("--out needs --design A or B")
    if not os.path.exists(args.rubcms):
        mg.fail(f"rubcms not found at {args.rubcms}: build it (cmake --build build --target rubcms) or give --rubcms")
    if args.check and args.design == "both":
        mg.fail("--check needs --design A or B")
    reports = {k: make(k, args) for k in (["A", "B"] if args.design == "both" else [args.design])}
    if args.check:
        return check_against(args.check, reports[args.design])
    if len(reports) == 2:
        fa, fb = reports["A"]["full_hz"][0], reports["B"]["full_hz"][0]
        print(f"first frequency: A {fa:.3f} Hz, B {fb:.3f} Hz ({(fb - fa) / fa:+.3%})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
