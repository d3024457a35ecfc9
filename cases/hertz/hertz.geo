// Hertz cylinder on a rigid flat, plane strain, half model (x >= 0) by symmetry
// (cases/hertz/README.md). Lengths in metres.
//   cylinder  quarter disc of radius R = 1 centred at (0, R): it touches the
//             flat at the origin; its cut (top) face y = R carries the load
//   flat      thin rectangle [-0.05, 0.5] x [-0.05, 0] under it (all nodes fixed)
// The two bodies keep their own nodes: the flat starts left of the symmetry
// line, so no geometric point is shared. Element size h_c = 0.005 (b / 20 for
// the b ~ 0.1 of the case) within 0.15 of the contact point, growing to 0.1 at
// 0.8 from it. Recombined quadrangles everywhere.
R = 1.0;
h_c = 0.005;   // element size at the contact
h_far = 0.1;   // element size far from it

// Cylinder (quarter disc).
Point(1) = {0, 0, 0, h_far};   // contact point
Point(2) = {R, R, 0, h_far};   // end of the arc
Point(3) = {0, R, 0, h_far};   // centre
Circle(1) = {1, 3, 2};         // arc: the slave surface
Line(2) = {2, 3};              // cut face, loaded
Line(3) = {3, 1};              // symmetry line x = 0
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};

// Rigid flat.
Point(11) = {-0.05, -0.05, 0, h_far};
Point(12) = {0.5, -0.05, 0, h_far};
Point(13) = {0.5, 0, 0, h_far};
Point(14) = {-0.05, 0, 0, h_far};
Line(11) = {11, 12};
Line(12) = {12, 13};
Line(13) = {13, 14};           // top of the flat: the master surface
Line(14) = {14, 11};
Curve Loop(2) = {11, 12, 13, 14};
Plane Surface(2) = {2};

// Refinement around the contact point.
Field[1] = Distance;
Field[1].PointsList = {1};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_c;
Field[2].SizeMax = h_far;
Field[2].DistMin = 0.15;
Field[2].DistMax = 0.8;
Background Field = 2;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromCurvature = 0;

Mesh.Algorithm = 6;            // frontal-Delaunay, then Blossom recombination (algorithm 8 crashes in Gmsh 4.8.4 here)
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 1;

Physical Surface("cylinder") = {1};
Physical Surface("flat") = {2};
Physical Curve("arc") = {1};
Physical Curve("load") = {2};
Physical Curve("axis") = {3};
Physical Curve("flat_top") = {13};
Physical Curve("flat_bottom") = {11};
Physical Curve("flat_sides") = {12, 14};
