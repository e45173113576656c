// One 30-degree sector of the paper's 12-blade idealised bladed disk, for
// scripts/models/make_bladed_disk.py (replicated 12 times and merged there). Units mm.
// Steel disk about the z axis: bore R 60 (clamped), web R 60-135 14 mm thick, rim
// R 135-150 50 mm wide; a flat blade of hexagonal section (chord 50, thickness 5,
// chamfers 6 mm so that LE and TE are vertices at mid-thickness), radial (along x)
// from R 142 (its root sunk 8 mm into the rim) to the tip at R 250, stagger 30 deg
// (chord from the axial z direction; the trailing edge towards -y: it trails the
// leading edge when the disk turns positively about +z). The sector spans -15..+15
// deg; its two side faces are meshed periodically (the +15 face is the -15 face
// turned by 30 deg), so the copies match node for node.
// Physical groups: volume "sector", surfaces "bore", "side_lo" (-15 deg), "side_hi"
// (+15 deg), points "le" and "te" (the blade tip's leading and trailing edges).
SetFactory("OpenCASCADE");
DefineConstant[
  HS = {4, Name "Parameters/element size (mm)"},
  HB = {3, Name "Parameters/element size on the blade (mm)"},
  STAGGER = {30, Name "Parameters/stagger (deg)"}
];
R_BORE = 60; R_WEB = 135; R_RIM = 150; WEB = 14; RIM = 50;
R_ROOT = 142; R_TIP = 250; CHORD = 50; T = 5; CH = 6;
half = Pi / 12;

// The disk: the (r, z) profile in the x-z plane, revolved by 30 deg from -15 deg.
pp[] = {};
pr[] = {R_BORE, R_WEB, R_WEB, R_RIM, R_RIM, R_WEB, R_WEB, R_BORE};
pz[] = {-WEB/2, -WEB/2, -RIM/2, -RIM/2, RIM/2, RIM/2, WEB/2, WEB/2};
For j In {0 : 7}
  pp[j] = newp;
  Point(pp[j]) = {pr[j], 0, pz[j]};
EndFor
For j In {0 : 7}
  pl[j] = newl;
  Line(pl[j]) = {pp[j], pp[(j + 1) % 8]};
EndFor
cl = newll;
Curve Loop(cl) = {pl[]};
profile = news;
Plane Surface(profile) = {cl};
Rotate {{0, 0, 1}, {0, 0, 0}, -half} { Surface{profile}; }
disk[] = Extrude {{0, 0, 1}, {0, 0, 0}, 2 * half} { Surface{profile}; };

// The blade: a hexagonal prism along x.
g = STAGGER * Pi / 180;
s[] = {-CHORD/2, -CHORD/2 + CH, CHORD/2 - CH, CHORD/2, CHORD/2 - CH, -CHORD/2 + CH};
n[] = {0, T/2, T/2, 0, -T/2, -T/2};
For j In {0 : 5}
  bp[j] = newp;
  Point(bp[j]) = {R_ROOT, -(s[j] * Sin(g) + n[j] * Cos(g)), s[j] * Cos(g) - n[j] * Sin(g)};
EndFor
For j In {0 : 5}
  bl[j] = newl;
  Line(bl[j]) = {bp[j], bp[(j + 1) % 6]};
EndFor
cb = newll;
Curve Loop(cb) = {bl[]};
section = news;
Plane Surface(section) = {cb};
blade[] = Extrude {R_TIP - R_ROOT, 0, 0} { Surface{section}; };
v[] = BooleanUnion{ Volume{disk[1]}; Delete; }{ Volume{blade[1]}; Delete; };

eps = 1e-3;
bore[] = Surface In BoundingBox{-1e9, -1e9, -WEB/2 - eps, 1e9, 1e9, WEB/2 + eps};
// Keep the bore: the surface whose points all lie at R_BORE (the only face inside R < 61).
boreS = -1;
For i In {0 : #bore[] - 1}
  bb[] = BoundingBox Surface{bore[i]};
  If (bb[0] < R_BORE + eps && bb[3] < R_BORE + eps)
    boreS = bore[i];
  EndIf
EndFor
all[] = Surface{:};
lo = -1; hi = -1;
For i In {0 : #all[] - 1}
  bb[] = BoundingBox Surface{all[i]};
  // Side faces: plane faces through the z axis at -15 and +15 deg; their bounding boxes
  // lie on the side y < 0 or y > 0 entirely and reach the bore radius.
  If (bb[0] < R_BORE * Cos(half) + eps && bb[4] < 0 && bb[1] < -R_BORE * Sin(half) + eps && bb[3] > R_RIM * Cos(half) - eps)
    lo = all[i];
  EndIf
  If (bb[0] < R_BORE * Cos(half) + eps && bb[1] > 0 && bb[4] > R_BORE * Sin(half) - eps && bb[3] > R_RIM * Cos(half) - eps)
    hi = all[i];
  EndIf
EndFor
tipLE = -1; tipTE = -1;
pts[] = Point{:};
For i In {0 : #pts[] - 1}
  c[] = Point{pts[i]};
  If (Fabs(c[0] - R_TIP) < eps && Fabs(c[1] + (s[0] * Sin(g))) < eps && Fabs(c[2] - s[0] * Cos(g)) < eps)
    tipLE = pts[i];
  EndIf
  If (Fabs(c[0] - R_TIP) < eps && Fabs(c[1] + (s[3] * Sin(g))) < eps && Fabs(c[2] - s[3] * Cos(g)) < eps)
    tipTE = pts[i];
  EndIf
EndFor
Printf("bore %g, side_lo %g, side_hi %g, le %g, te %g", boreS, lo, hi, tipLE, tipTE);
Periodic Surface {hi} = {lo} Rotate {{0, 0, 1}, {0, 0, 0}, 2 * half};
Physical Volume("sector") = {v[]};
Physical Surface("bore") = {boreS};
Physical Surface("side_lo") = {lo};
Physical Surface("side_hi") = {hi};
Physical Point("le") = {tipLE};
Physical Point("te") = {tipTE};
MeshSize{:} = HS;
bladePts[] = Point In BoundingBox{R_WEB + 5, -1e9, -1e9, 1e9, 1e9, 1e9};
MeshSize{bladePts[]} = HB;
Mesh.CharacteristicLengthMax = HS;
Mesh.ElementOrder = 2;
Mesh.SecondOrderLinear = 1;
Mesh.HighOrderOptimize = 0;
Mesh.SaveGroupsOfNodes = 1;
