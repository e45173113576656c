#!/usr/bin/python3
"""Generates the paper's 12-blade idealised bladed disk from scratch with gmsh and
CalculiX, reduced by rubcms onto the LE and TE tip nodes of every blade:

  data/models/bladed_disk_102/   72 physical + 30 generalised = 102 DOFs (the paper's size)
  data/models/bladed_disk_172/   72 + 100 = 172 DOFs (gets the third family right)

One 30-degree sector (disk_sector.geo) is meshed with periodic side faces, turned 12
times and merged node for node; the bore is clamped. The mode families are told apart
by nodal diameter, found by a DFT over the 12 blades of the tip displacements in
cylindrical components; the full model is held against CalculiX's own cyclic-symmetry
model of the sector (*CYCLIC SYMMETRY MODEL, N=12), a reference independent of the
replication. Each model folder gets README.md with the frequency table by family and
nodal diameter, full against reduced.

    scripts/models/make_bladed_disk.py                    # both models, into data/models/
    scripts/models/make_bladed_disk.py --only 102 --out /tmp/d --check data/models/bladed_disk_102
"""

import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import modelgen as mg  # noqa: E402

N = 12
SECTOR = 2 * math.pi / N
MODELS = {"102": 30, "172": 100}  # name: fixed-interface modes
FAMILIES = 3
SWEEP = [30, 32, 60, 100]         # modes of the reduction-error table


def rotate(xyz, angle):
    c, s = math.cos(angle), math.sin(angle)
    x, y, z = xyz
    return (c * x - s * y, s * x + c * y, z)


def blade_name(k, edge):
    return f"b{k + 1:02d}{edge}"


def replicate(nodes, elements, nsets):
    """The 12-sector disk: node ids, coordinates, elements, node sets; and the largest
    distance between merged face nodes (mm)."""
    lo, hi = nsets["side_lo"], nsets["side_hi"]
    size = max(max(abs(c) for c in xyz) for xyz in nodes.values())
    # Pair each +15 deg face node with the -15 deg face node it is turned into.
    lo_pts = np.array([rotate(nodes[i], SECTOR) for i in lo])
    pair, worst_pair = {}, 0.0
    for h in hi:
        d = np.linalg.norm(lo_pts - np.array(nodes[h]), axis=1)
        j = int(np.argmin(d))
        if d[j] > 1e-8 * size:
            mg.fail(f"side face node {h} has no partner on the other face (nearest {d[j]:.3g} mm): "
                    "the periodic faces do not match")
        pair[h] = lo[j]
        worst_pair = max(worst_pair, float(d[j]))
    if len(set(pair.values())) != len(lo) or len(lo) != len(hi):
        mg.fail("the periodic faces do not match node for node")
    hi_set = set(hi)
    own = [i for i in sorted(nodes) if i not in hi_set]  # nodes each copy owns
    index = {i: k for k, i in enumerate(own)}
    per = len(own)

    def gid(copy, i):
        if i in hi_set:
            return (((copy + 1) % N) * per) + index[pair[i]] + 1
        return copy * per + index[i] + 1

    coords, all_elements, worst_merge = {}, [], 0.0
    for copy in range(N):
        for i in own:
            coords[gid(copy, i)] = rotate(nodes[i], copy * SECTOR)
    for copy in range(N):
        for h in hi:  # the merged nodes: where this copy puts them against where the next one does
            p = np.array(rotate(nodes[h], copy * SECTOR))
            worst_merge = max(worst_merge, float(np.linalg.norm(p - np.array(coords[gid(copy, h)]))))
        for e, c in elements:
            all_elements.append((copy * len(elements) + e, [gid(copy, i) for i in c]))
    sets = {"BORE": sorted({gid(copy, i) for copy in range(N) for i in nsets["bore"]})}
    for copy in range(N):
        for edge in ("le", "te"):
            sets[blade_name(copy, edge)] = [gid(copy, nsets[edge][0])]
    return coords, all_elements, sets, worst_pair, worst_merge


def cyclic_reference(work, nodes, elements, nsets):
    """Frequencies by nodal diameter (0..6) of ccx's cyclic-symmetry model of one sector."""
    hi = set(nsets["side_hi"])
    sets = {"BORE_FREE": [i for i in nsets["bore"] if i not in hi],  # a dependent node cannot be clamped too
            "SIDE_LO": nsets["side_lo"], "SIDE_HI": nsets["side_hi"]}
    mg.write_mesh(os.path.join(work, "sector_mesh.inp"), nodes, elements, sets)
    deck = os.path.join(work, "cyclic.inp")
    mg.write_deck(deck, "sector_mesh.inp", "BORE_FREE", "12-blade disk: cyclic-symmetry reference")
    with open(deck, "a") as f:
        f.write("*SURFACE, NAME=SLO, TYPE=NODE\nSIDE_LO\n*SURFACE, NAME=SHI, TYPE=NODE\nSIDE_HI\n"
                "*TIE, NAME=CYC, CYCLIC SYMMETRY\nSHI, SLO\n"
                "*CYCLIC SYMMETRY MODEL, N=12, NGRAPH=1, TIE=CYC\n0., 0., 0., 0., 0., 1.\n"
                f"*STEP\n*FREQUENCY\n{2 * FAMILIES + 4}\n*SELECT CYCLIC SYMMETRY MODES, NMIN=0, NMAX={N // 2}\n*END STEP\n")
    mg.run([mg.need("ccx"), "-i", "cyclic"], cwd=work, log=os.path.join(work, "cyclic.log"), quiet=True)
    by_nd, inside = {}, False
    with open(os.path.join(work, "cyclic.dat")) as f:
        for line in f:
            if "E I G E N V A L U E" in line:
                inside = True
                continue
            parts = line.split()
            if inside and len(parts) == 6 and parts[0].isdigit() and parts[1].isdigit():
                by_nd.setdefault(int(parts[0]), []).append(float(parts[4]))
            elif inside and ("P A R T" in line or "E F F E C T" in line or "T U R N" in line):
                inside = False
    if not by_nd:
        mg.fail(f"no nodal-diameter output in {work}/cyclic.dat")
    # ccx lists a pair's frequency twice (cosine and sine modes): keep each once.
    out = {}
    for nd, f in by_nd.items():
        f = sorted(f)
        uniq = [f[0]]
        for x in f[1:]:
            if abs(x - uniq[-1]) > 1e-6 * x:
                uniq.append(x)
        out[nd] = uniq
    return out


def classify(shapes_csv, model):
    """(frequency, nodal diameter, energy fraction in it) of each mode of `model` (full or
    reduced) from the tip displacements of the 12 blades in cylindrical components."""
    with open(shapes_csv) as f:
        header = f.readline().strip().split(",")
        rows = [l.strip().split(",") for l in f if l.startswith(model + ",")]
    col = {name: i for i, name in enumerate(header)}
    out = []
    for r in rows:
        hz = float(r[2])
        u = np.zeros((N, 6))
        for k in range(N):
            c, s = math.cos(k * SECTOR), math.sin(k * SECTOR)
            for e, edge in enumerate(("le", "te")):
                x, y, z = (float(r[col[f"{blade_name(k, edge)}.{a}"]]) for a in "xyz")
                u[k, 3 * e:3 * e + 3] = (c * x + s * y, -s * x + c * y, z)
        spectrum = np.fft.fft(u, axis=0)
        energy = np.sum(np.abs(spectrum) ** 2, axis=1)
        folded = np.array([energy[0]] + [energy[n] + energy[N - n] for n in range(1, N // 2)] + [energy[N // 2]])
        nd = int(np.argmax(folded))
        out.append((hz, nd, float(folded[nd] / folded.sum())))
    return out


def by_family(modes):
    """{(family, nd): frequency} from classified modes: the j-th distinct frequency of a
    nodal diameter is family j (a degenerate pair counts once)."""
    per = {}
    for hz, nd, _ in sorted(modes):
        f = per.setdefault(nd, [])
        if not f or abs(hz - f[-1]) > 1e-6 * hz:
            f.append(hz)
    return {(j + 1, nd): f[j] for nd, f in per.items() for j in range(len(f))}


def pair_split(modes):
    """Largest relative split of the degenerate pairs (ND 1..5) among the classified modes."""
    worst = 0.0
    for nd in range(1, N // 2):
        f = sorted(hz for hz, n, _ in modes if n == nd)
        for j in range(0, len(f) - 1, 2):
            worst = max(worst, abs(f[j + 1] - f[j]) / f[j])
    return worst


def family_table(ref, other, name_ref, name_other):
    rows = ["| family | " + " | ".join(f"ND{n}" for n in range(N // 2 + 1)) + " |",
            "|---|" + "---|" * (N // 2 + 1)]
    for fam in range(1, FAMILIES + 1):
        cells = []
        for nd in range(N // 2 + 1):
            a, b = ref.get((fam, nd)), other.get((fam, nd)) if other else None
            if a is None:
                cells.append("-")
            elif b is None:
                cells.append(f"{a:.3f}")
            else:
                cells.append(f"{a:.3f} / {b:.3f} ({(b - a) / a:+.1e})")
        rows.append(f"| {fam} | " + " | ".join(cells) + " |")
    legend = f"Each cell: {name_ref} (Hz)" + (f" / {name_other} (Hz) (relative error)" if other else "")
    return legend + "\n\n" + "\n".join(rows)


def worst_by_family(ref, other):
    out = {}
    for (fam, nd), a in ref.items():
        if fam <= FAMILIES and (fam, nd) in other:
            out[fam] = max(out.get(fam, 0.0), abs(other[(fam, nd)] - a) / a)
    return out


def reduce(args, deck, out, modes, extra=()):
    boundary = [f"{blade_name(k, 'le')},{blade_name(k, 'te')}@blade{k + 1}" for k in range(N)]
    return mg.rubcms(args.rubcms, deck, out, boundary, modes,
                     ["--compare", str(args.compare), "--shapes"] + list(extra))


def disk_deck(hs, hb, work):
    """Meshes the sector (element sizes hs, hb in mm), replicates and merges it into
    work/disk.inp; returns the deck, the sector's nodes, elements and node sets, the
    disk's nodes and elements, and the face and merge mismatches (mm)."""
    here = os.path.dirname(os.path.abspath(__file__))
    raw = os.path.join(work, "sector_gmsh.inp")
    mg.gmsh(os.path.join(here, "disk_sector.geo"), raw, {"HS": hs, "HB": hb}, log=os.path.join(work, "gmsh.log"))
    nodes, elements, nsets = mg.read_gmsh_inp(raw)
    for need in ("bore", "side_lo", "side_hi", "le", "te"):
        if not nsets.get(need):
            mg.fail(f"gmsh wrote no node set '{need}' (see {work}/gmsh.log)")
    coords, all_elements, sets, worst_pair, worst_merge = replicate(nodes, elements, nsets)
    print(f"sector: {len(nodes)} nodes, {len(elements)} C3D10; disk: {len(coords)} nodes, {len(all_elements)} C3D10; "
          f"periodic faces match to {worst_pair:.2e} mm, merged nodes to {worst_merge:.2e} mm")
    mg.write_mesh(os.path.join(work, "disk_mesh.inp"), coords, all_elements, sets)
    deck = os.path.join(work, "disk.inp")
    mg.write_deck(deck, "disk_mesh.inp", "BORE", "12-blade idealised bladed disk (scripts/models/make_bladed_disk.py)")
    return deck, nodes, elements, nsets, coords, all_elements, worst_pair, worst_merge


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--rubcms", default=mg.default_rubcms())
    p.add_argument("--only", choices=sorted(MODELS), help="one model only")
    p.add_argument("--out", help="output folder (with --only; default data/models/bladed_disk_<name>)")
    p.add_argument("--work", help="folder for the gmsh and ccx files (default: a new temporary folder)")
    p.add_argument("--hs", type=float, default=20.0, help="element size on the disk, mm")
    p.add_argument("--hb", type=float, default=16.0, help="element size on the blades, mm")
    p.add_argument("--compare", type=int, default=48, help="lowest modes compared (3 families x 12 blades and more)")
    p.add_argument("--sweep", action="store_true", help="also reduce with 30, 32, 60, 100 modes for the error table")
    p.add_argument("--check", help="a committed model folder: fail unless the new frequencies reproduce its report.json")
    args = p.parse_args()
    if args.out and not args.only:
        mg.fail("--out needs --only")
    if not os.path.exists(args.rubcms):
        mg.fail(f"rubcms not found at {args.rubcms}: build it (cmake --build build --target rubcms) or give --rubcms")
    work = mg.work_folder(args.work, "bladed-disk")
    deck, nodes, elements, nsets, coords, all_elements, worst_pair, worst_merge = disk_deck(args.hs, args.hb, work)
    cyclic = cyclic_reference(work, nodes, elements, nsets)
    cyc = {(j + 1, nd): f[j] for nd, f in cyclic.items() for j in range(len(f))}

    names = [args.only] if args.only else sorted(MODELS, key=int)
    results = {}
    for name in names:
        out = os.path.abspath(args.out or os.path.join(mg.ROOT, "data", "models", f"bladed_disk_{name}"))
        report = reduce(args, deck, out, MODELS[name])
        full = classify(os.path.join(out, "shapes.csv"), "full")
        red = classify(os.path.join(out, "shapes.csv"), "reduced")
        results[name] = (out, report, full, red)
    sweep = {}
    if args.sweep:
        for m in SWEEP:
            o = os.path.join(work, f"sweep_{m}")
            r = reduce(args, deck, o, m, ["--quiet"])
            sweep[m] = (r, classify(os.path.join(o, "shapes.csv"), "reduced"),
                        classify(os.path.join(o, "shapes.csv"), "full"))
    geometry = {"sector_nodes": len(nodes), "sector_elements": len(elements), "nodes": len(coords),
                "elements": len(all_elements), "face_match_mm": worst_pair, "merge_mm": worst_merge,
                "hs": args.hs, "hb": args.hb}
    status = 0
    for name, (out, report, full, red) in results.items():
        summary = write_outputs(out, name, report, full, red, cyc, geometry, sweep)
        if args.check:
            status |= check_against(args.check, summary)
    return status


def write_outputs(out, name, report, full, red, cyc, geometry, sweep):
    ff, rf = by_family(full), by_family(red)
    full_vs_cyclic = worst_by_family(cyc, ff)
    red_vs_full = worst_by_family(ff, rf)
    summary = {"model": name, "geometry": geometry, "full_pair_split": pair_split(full),
               "reduced_pair_split": pair_split(red), "full_vs_cyclic": full_vs_cyclic, "reduced_vs_full": red_vs_full,
               "purity_min": min(p for _, _, p in full + red),
               "cyclic_hz": {f"{fam},{nd}": v for (fam, nd), v in sorted(cyc.items()) if fam <= FAMILIES},
               "full_hz": {f"{fam},{nd}": v for (fam, nd), v in sorted(ff.items()) if fam <= FAMILIES},
               "reduced_hz": {f"{fam},{nd}": v for (fam, nd), v in sorted(rf.items()) if fam <= FAMILIES},
               "sweep": {str(m): worst_by_family(by_family(s[2]), by_family(s[1])) for m, s in sweep.items()}}
    with open(os.path.join(out, "families.json"), "w") as f:
        json.dump(summary, f, indent=1, sort_keys=True)
    mg.write_model_toml(out, report)
    write_readme(out, name, report, summary, cyc, ff, rf)
    print(f"bladed_disk_{name}: worst error by family (reduced vs full) " +
          ", ".join(f"{k}: {v:.2e}" for k, v in sorted(red_vs_full.items())) +
          f"; pairs split {summary['reduced_pair_split']:.1e} (full {summary['full_pair_split']:.1e}); "
          f"full vs cyclic {max(full_vs_cyclic.values()):.1e}")
    return summary


def check_against(folder, summary):
    with open(os.path.join(folder, "families.json")) as f:
        old = json.load(f)
    bad = []
    # The physics the committed model stands on, checked on the regenerated one: the
    # periodic faces match node for node, the full model is CalculiX's cyclic-symmetry
    # model to its printed digits, degenerate pairs stay degenerate in both models.
    g = summary["geometry"]
    if g["face_match_mm"] > 1e-9 or g["merge_mm"] > 1e-9:
        bad.append(f"sector faces match to {g['face_match_mm']:.1e} mm, merged nodes to {g['merge_mm']:.1e} mm (> 1e-9)")
    if max(summary["full_vs_cyclic"].values()) > 1e-6:
        bad.append(f"full model vs ccx's cyclic-symmetry model: {max(summary['full_vs_cyclic'].values()):.1e} (> 1e-6)")
    for key in ("full_pair_split", "reduced_pair_split"):
        if summary[key] > 1e-7:
            bad.append(f"{key} {summary[key]:.1e} (> 1e-7): a degenerate pair split")
    for key in ("full_hz", "reduced_hz"):
        for k, v in old[key].items():
            w = summary[key].get(k)
            if w is None or abs(w - v) > 1e-6 * v:
                bad.append(f"{key}[{k}]: committed {v}, regenerated {w}")
    if bad:
        print("the regenerated model does not reproduce " + folder + ":\n  " + "\n  ".join(bad[:10]), file=sys.stderr)
        return 1
    print(f"regenerated frequencies reproduce {folder}/families.json to 1e-6; faces, cyclic reference and pairs hold")
    return 0


def write_readme(out, name, r, s, cyc, ff, rf):
    g = s["geometry"]
    m = r["modes"]
    other = "172" if name == "102" else "102"
    sweep_rows = ""
    if s["sweep"]:
        sweep_rows = ("\nWorst relative error per family (reduced against full) with the 72 tip DOFs and m "
                      "fixed-interface modes:\n\n| DOFs | m | family 1 | family 2 | family 3 |\n|---|---|---|---|---|\n" +
                      "\n".join(f"| {72 + int(k)} | {k} | " + " | ".join(f"{v.get(str(f), v.get(f, float('nan'))):.1e}"
                                                                            for f in (1, 2, 3)) + " |"
                                for k, v in sorted(s["sweep"].items(), key=lambda kv: int(kv[0]))) + "\n")
    verdict = ("The paper says its 102-DOF model (72 physical + 30 generalised) was \"correct for the first "
               "three families of diametral modes\". For this geometry that holds for families 1 and 2 "
               f"(worst {s['reduced_vs_full'].get(1, 0):.1e} and {s['reduced_vs_full'].get(2, 0):.1e}) but not for "
               f"family 3 (worst {s['reduced_vs_full'].get(3, 0):.1e}); the 172-DOF model (m = 100) gets the third "
               "family right." if name == "102" else
               "This is the larger reduction beside the paper's 102-DOF size (`../bladed_disk_102/`): with 100 "
               "fixed-interface modes the third family is right too (worst errors per family "
               + ", ".join(f"{v:.1e}" for _, v in sorted(s["reduced_vs_full"].items())) + ").")
    text = f"""# 12-blade idealised bladed disk, {r['reduced_dofs']} DOFs

The bladed disk of the paper's "idealised twelve blade rotor example" (a flexible disk whose
diametral modes separate in frequency; 2 master nodes on the tip of each blade), as a
Craig-Bampton reduced model written by `rubcms` from a CalculiX model: the 24 tip nodes
(72 DOFs) + {m} fixed-interface modes = {r['reduced_dofs']} DOFs. The other reduction is in
`../bladed_disk_{other}/`. Generated from scratch by

    scripts/models/make_bladed_disk.py --only {name}      # gmsh + ccx + rubcms (CMake target model_bladed_disk: both)

{verdict}

## Geometry and FE model (scripts/models/disk_sector.geo)

Steel (E 210 GPa, nu 0.3, rho 7800 kg/m^3) disk about the z axis: bore R 60 mm (clamped), web
R 60-135 mm 14 mm thick, rim R 135-150 mm 50 mm wide; 12 flat blades of hexagonal section
(chord 50 mm, thickness 5 mm, 6 mm chamfers so that LE and TE are mesh nodes at mid-thickness),
span R 150-250 mm (root sunk 8 mm into the rim), stagger 30 deg (chord from the axial direction;
the trailing edge trails the leading edge for rotation positive about +z). One 30-degree sector
meshed by gmsh with periodic side faces ({g['sector_nodes']} nodes, {g['sector_elements']}
straight-sided C3D10, element size {g['hs']:g} mm on the disk and {g['hb']:g} mm on the blade),
turned 12 times and merged node for node: the periodic faces match to {g['face_match_mm']:.1e} mm,
the merged nodes to {g['merge_mm']:.1e} mm. The whole disk: {g['nodes']} nodes,
{g['elements']} C3D10, {r['full_dofs']} free DOFs (the paper's: 6204 tetrahedra, 38700 DOFs).

## The reduced model

- `M.mtx`, `K.mtx`, `dofs.csv`, `model.toml` (the `[model]` table of a case), `report.json`
  (rubcms's measurements), `shapes.csv` (tip displacements of the lowest full and reduced modes),
  `families.json` (the tables below as numbers).
- Units: SI (m, kg, s, N); the FE deck is in mm, t, s, N and rubcms converted.
- No centrifugal stiffening (as in the paper: "not included for this idealised example"), one speed.
- DOFs: for blade k = 1..12 (at angle (k - 1) * 30 deg about +z), its tip nodes `bKKle` and
  `bKKte` (`b01le`, `b01te`, ..., `b12te`), x y z each, in partition `bladeK`; then the
  generalised coordinates `q1`..`q{m}` (fixed-interface modes of the whole disk, mass-normalised,
  K_qq = diag(omega^2)) in partition `other`: they couple all blades. This is one structure: a
  modulus factor (temperature) must scale every partition of it alike, or none.
- The model's frame is the stationary frame of DESIGN.md (z axial, rotation positive about +z);
  tip displacements are in it (not in blade-local axes).

Tip nodes (radius and angle about the z axis, axial = z):

{mg.node_table(r)}

On each blade the trailing edge sits {abs(r['boundary_nodes'][1]['angle_deg'] - r['boundary_nodes'][0]['angle_deg']):.3f} deg
behind the leading edge in angle and {abs(r['boundary_nodes'][1]['axial'] - r['boundary_nodes'][0]['axial']) * 1000:.2f} mm
downstream.

## Frequencies by family and nodal diameter

Each mode's nodal diameter (ND) is the harmonic holding its energy in a DFT over the 12 blades of
the tip displacements in cylindrical components (every mode is pure: at most a fraction
{1 - s['purity_min']:.1e} of its energy lies outside its harmonic); within one ND the j-th frequency is
family j. Degenerate pairs (ND 1-5) stay degenerate: the largest split is
{s['full_pair_split']:.1e} in the full model and {s['reduced_pair_split']:.1e} in the reduced one.

The full model against CalculiX's own cyclic-symmetry model of one sector (an independent
reference; worst relative difference {max(s['full_vs_cyclic'].values()):.1e}, ccx prints 7 digits):

{family_table(cyc, ff, "cyclic-symmetry sector", "full 12-sector model")}

The reduced model ({r['reduced_dofs']} DOFs) against the full model:

{family_table(ff, rf, "full", "reduced")}

Worst relative error per family: """ + ", ".join(f"family {k}: {v:.2e}" for k, v in sorted(s["reduced_vs_full"].items())) + f""".
{sweep_rows}
Static flexibility of the tip nodes, reduced against full: {r['static_flexibility']['max_relative_error']:.1e}.

## Cost

{mg.timing_line(r)}.
"""
    with open(os.path.join(out, "README.md"), "w") as f:
        f.write(text)


if __name__ == "__main__":
    sys.exit(main())
