#!/usr/bin/env python3
"""Writes the mirror image (y -> -y) of the reduced rotor 37 blade (data/models/rotor37).

The mesh's rotation axis z points upstream and the blade turns clockwise about it
(its trailing edge, at a larger angle about z, trails the leading edge); rub turns
rotors positively about +z. Mirrored through the xz plane, the blade turns positively
and its geometry and modes are those of the original seen in a mirror: M' = S M S,
K' = S K S with S = diag(-1 on the boundary y DOFs, +1 elsewhere) (the fixed-interface
modes keep their coordinates: their coupling to the y DOFs changes sign). Bit for bit
reproducible:

    python3 data/paper/rotor37_mirrored/mirror.py     # from the repository root
"""
import os

here = os.path.dirname(os.path.abspath(__file__))
src = os.path.join(here, "..", "..", "models", "rotor37")

flip = set()
with open(os.path.join(src, "dofs.csv")) as f:
    next(f)
    for line in f:
        index, node, comp, part = line.strip().split(",")
        if comp == "y":
            flip.add(int(index))

for name in ["M.mtx", "K.mtx", "K1.mtx"]:
    out = []
    with open(os.path.join(src, name)) as f:
        size_seen = False
        for line in f:
            if line.startswith("%"):
                out.append(line if not line.startswith("% source") else line)
                continue
            if not size_seen:
                size_seen = True
                out.insert(1, "% mirrored y -> -y by data/paper/rotor37_mirrored/mirror.py from data/models/rotor37/" + name + "\n")
                out.append(line)
                continue
            i, j, v = line.split()
            if (int(i) in flip) != (int(j) in flip):
                v = v[1:] if v.startswith("-") else "-" + v
            out.append("%s %s %s\n" % (i, j, v))
    with open(os.path.join(here, name), "w") as f:
        f.writelines(out)
with open(os.path.join(src, "dofs.csv")) as f, open(os.path.join(here, "dofs.csv"), "w") as g:
    g.write(f.read())
