// ipe tutorial airwayBifurcation: geometry and tetrahedral mesh (gmsh >= 4.8,
// OpenCASCADE). Lengths in millimetres here (gmshToFoam keeps them; Allrun
// scales the mesh to metres). The parameters are defaults only: Allrun passes
// the values of system/geometryDict with -setnumber.
//
// Geometry: parent tube along +x1 from x1 = -Lp to the junction at the origin,
// two daughter tubes from the origin in the x1-x2 plane at +-alpha/2 to x1
// (alpha: the total branching angle between the daughter axes), all of
// diameter D; the daughter length Ld is measured on its axis from the origin.
// OpenCASCADE BooleanUnion of the three cylinders (their end discs at the
// origin lie inside the union, so no junction sphere is needed), then a
// Fillet of radius rc on the carina ridge (the two daughters' intersection
// curve in the plane x2 = 0) and, if rb > 0, of radius rb on the outer
// parent/daughter intersection curves.
//
// Mesh: tetrahedra of size h in the core, refined to hw at the wall over a
// distance dw (Distance + Threshold background field), optimised.
// Physical groups (patch names in OpenFOAM): inlet, outlet1 (daughter at
// +x2), outlet2 (daughter at -x2), wall; volume: fluid.

SetFactory("OpenCASCADE");

DefineConstant[
    D     = {6,    Name "Geometry/diameter D [mm]"},
    Lp    = {30,   Name "Geometry/parent length [mm]"},
    Ld    = {24,   Name "Geometry/daughter length on axis [mm]"},
    alpha = {60,   Name "Geometry/branching angle, total [deg]"},
    rc    = {0.6,  Name "Geometry/carina radius [mm]"},
    rb    = {0,    Name "Geometry/outer-wall bend radius [mm] (0: sharp)"},
    h     = {0.6,  Name "Mesh/core cell size [mm]"},
    hw    = {0.3,  Name "Mesh/wall cell size [mm]"},
    dw    = {1.0,  Name "Mesh/distance over which size goes hw -> h [mm]"}
];

R  = D/2;
th = 0.5*alpha*Pi/180;
e  = 1e-3*R;

Cylinder(1) = {-Lp, 0, 0, Lp, 0, 0, R};
Cylinder(2) = {0, 0, 0, Ld*Cos(th),  Ld*Sin(th), 0, R};
Cylinder(3) = {0, 0, 0, Ld*Cos(th), -Ld*Sin(th), 0, R};
v() = BooleanUnion{ Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
If (#v() != 1)
    Error("bifurcation.geo: the union has %g volumes, expected 1", #v());
    Abort;
EndIf

// carina ridge: from (0, 0, -R) over the tip (R/sin(th), 0, 0) to (0, 0, R)
If (rc > 0)
    c() = Curve In BoundingBox{-e, -e, -R - e, R/Sin(th) + e, e, R + e};
    If (#c() < 1)
        Error("bifurcation.geo: carina ridge not found");
        Abort;
    EndIf
    v() = Fillet{v()}{c()}{rc};
EndIf
// outer parent/daughter intersection curves (x1 in [-R sin th, 0])
If (rb > 0)
    b() = Curve In BoundingBox{-R*Sin(th) - e, -R - e, -R - e, e, R + e, R + e};
    v() = Fillet{v()}{b()}{rb};
EndIf

// end discs: inlet at x1 = -Lp, outlets at the daughter ends
cx = Ld*Cos(th); cy = Ld*Sin(th);
sIn()  = Surface In BoundingBox{-Lp - e, -R - e, -R - e, -Lp + e, R + e, R + e};
sOut1() = Surface In BoundingBox{cx - R - e,  cy - R - e, -R - e, cx + R + e,  cy + R + e, R + e};
sOut2() = Surface In BoundingBox{cx - R - e, -cy - R - e, -R - e, cx + R + e, -cy + R + e, R + e};
If (#sIn() != 1 || #sOut1() != 1 || #sOut2() != 1)
    Error("bifurcation.geo: end discs not found (%g %g %g)", #sIn(), #sOut1(), #sOut2());
    Abort;
EndIf
sAll() = Boundary{ Volume{v()}; };
sWall() = sAll();
sWall() -= {sIn(), sOut1(), sOut2()};

Physical Surface("inlet")   = {sIn()};
Physical Surface("outlet1") = {sOut1()};
Physical Surface("outlet2") = {sOut2()};
Physical Surface("wall")    = {sWall()};
Physical Volume("fluid")    = {v()};

// size field: hw on the wall, growing linearly to h at distance dw
Field[1] = Distance;
Field[1].SurfacesList = {sWall()};
Field[1].NNodesByEdge = 100;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = hw;
Field[2].SizeMax = h;
Field[2].DistMin = 0;
Field[2].DistMax = dw;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeMax = h;

Mesh.Algorithm = 6;        // Frontal-Delaunay surfaces
Mesh.Algorithm3D = 1;      // Delaunay volume
Mesh.Optimize = 1;
Mesh.OptimizeThreshold = 0.4;
Mesh.Smoothing = 5;
