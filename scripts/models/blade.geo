// Full-chord compressor blade (the paper's full-chord tip rub example), for
// scripts/models/make_blade.py: a twisted, leaned blade lofted (ThruSections)
// through 6 hexagonal sections. Units mm.
//   radial x from R_HUB (root) to R_HUB + SPAN (tip), axial z, tangential y (the
//   rotation is positive about +z, so +y is the direction of rotation at the blade);
//   chord CHORD, thickness from 6 mm at the root to TT at the tip (linear),
//   stagger (chord from the axial direction) from 25 deg at the root to 45 deg
//   at the tip (linear), circumferential lean y = LEAN * eta^2 (eta = span fraction);
//   hexagonal section: LE and TE are vertices at mid-thickness, chamfers CH long.
// Physical groups: volume "blade", surface "root" (clamped), points "le", "c25",
// "c50", "c75", "te": the tip nodes at mid-thickness (chord fractions 0, .25, .5, .75, 1).
SetFactory("OpenCASCADE");
DefineConstant[
  LEAN = {15, Name "Parameters/lean (mm)"},
  TT = {3, Name "Parameters/tip thickness (mm)"},
  HS = {3, Name "Parameters/element size (mm)"},
  R_HUB = {200, Name "Parameters/root radius (mm)"},
  SPAN = {100, Name "Parameters/span (mm)"},
  CHORD = {50, Name "Parameters/chord (mm)"},
  CH = {6, Name "Parameters/chamfer (mm)"}
];
NS = 6;
For k In {0 : NS - 1}
  eta = k / (NS - 1);
  x = R_HUB + eta * SPAN;
  t = 6 + (TT - 6) * eta;
  g = (25 + 20 * eta) * Pi / 180;
  yl = LEAN * eta^2;
  // Section points (s along the chord from its middle, n across it).
  s[] = {-CHORD/2, -CHORD/2 + CH, CHORD/2 - CH, CHORD/2, CHORD/2 - CH, -CHORD/2 + CH};
  n[] = {0, t/2, t/2, 0, -t/2, -t/2};
  For j In {0 : 5}
    p[j] = newp;
    Point(p[j]) = {x, -(yl + s[j] * Sin(g) + n[j] * Cos(g)), s[j] * Cos(g) - n[j] * Sin(g)};
  EndFor
  For j In {0 : 5}
    l[j] = newl;
    Line(l[j]) = {p[j], p[(j + 1) % 6]};
  EndFor
  w[k] = newll;
  Wire(w[k]) = {l[0], l[1], l[2], l[3], l[4], l[5]};
  If (k == NS - 1)
    tipLE = p[0];
    tipTE = p[3];
    // Interior tip points at mid-thickness, chord fractions 0.25, 0.5, 0.75.
    For q In {1 : 3}
      sq = -CHORD/2 + q * CHORD / 4;
      tp[q - 1] = newp;
      Point(tp[q - 1]) = {x, -(yl + sq * Sin(g)), sq * Cos(g)};
    EndFor
  EndIf
EndFor
ThruSections(1) = {w[0], w[1], w[2], w[3], w[4], w[5]};
v[] = {1};

// The root and tip faces: the plane faces at x = R_HUB and x = R_HUB + SPAN.
eps = 1e-2;
root[] = Surface In BoundingBox{R_HUB - eps, -1e9, -1e9, R_HUB + eps, 1e9, 1e9};
tip[] = Surface In BoundingBox{R_HUB + SPAN - eps, -1e9, -1e9, R_HUB + SPAN + eps, 1e9, 1e9};
Point{tp[0], tp[1], tp[2]} In Surface{tip[0]};
Physical Volume("blade") = {v[0]};
Physical Surface("root") = {root[0]};
Physical Point("le") = {tipLE};
Physical Point("c25") = {tp[0]};
Physical Point("c50") = {tp[1]};
Physical Point("c75") = {tp[2]};
Physical Point("te") = {tipTE};
Mesh.CharacteristicLengthMax = HS;
Mesh.CharacteristicLengthMin = HS / 4;
Mesh.ElementOrder = 2;
Mesh.SecondOrderLinear = 1;
Mesh.HighOrderOptimize = 0;
Mesh.SaveGroupsOfNodes = 1;
