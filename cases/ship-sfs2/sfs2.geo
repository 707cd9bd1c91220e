// The TTCP Simple Frigate Shape 2 (SFS2), after
// ../../../shared/reference/geometry.md sections 3 and 4(c): the shapes of a
// public Gmsh script [G] (its repository not identifiable; SFS2, not SFS1, is
// a judgement of moderate confidence there). Frame: East-North-Up (X East,
// Y North, Z up), metres; origin at the waterline, on the centreline, at the
// stern; bow toward -X (West). The case reads it with cfd.geometry.frame:
// east-north-up. The ship sits on the sea (no draft): its bottom is the sea.
SetFactory("OpenCASCADE");
ft = 0.3048;
half_beam = 22.5 * ft;   // 45 ft beam [G]

// Flight deck block: 90 ft long, deck 15 ft above the water [G].
Box(1) = {-90 * ft, -half_beam, 0, 90 * ft, 2 * half_beam, 15 * ft};
// Hull and superstructure ("body"): 90-320 ft from the stern, 35 ft high; the hangar face at 90 ft [G].
Box(2) = {-320 * ft, -half_beam, 0, 230 * ft, 2 * half_beam, 35 * ft};
// The tower on the roof: 140-160 ft, 10 ft wide, top at 55 ft [G].
Box(3) = {-160 * ft, -5 * ft, 35 * ft, 20 * ft, 10 * ft, 20 * ft};
// The bow wedge ("nose"): a triangle (-320, +-22.5) - (-455, 0) ft, 15 ft high [G].
Point(101) = {-320 * ft, -half_beam, 0};
Point(102) = {-455 * ft, 0, 0};
Point(103) = {-320 * ft, half_beam, 0};
Line(101) = {101, 102};
Line(102) = {102, 103};
Line(103) = {103, 101};
Curve Loop(101) = {101, 102, 103};
Plane Surface(101) = {101};
nose[] = Extrude{0, 0, 15 * ft}{ Surface{101}; };

// One solid, so that the faces the parts share are inside it.
ship() = BooleanUnion{ Volume{2}; Delete; }{ Volume{1}; Volume{3}; Volume{nose[1]}; Delete; };
all() = Boundary{ Volume{ship()}; };
deck() = Surface In BoundingBox{-90 * ft - 0.01, -half_beam - 0.01, 15 * ft - 0.01, 0.01, half_beam + 0.01, 15 * ft + 0.01};
hangar_face() = Surface In BoundingBox{-90 * ft - 0.01, -half_beam - 0.01, 15 * ft - 0.01, -90 * ft + 0.01, half_beam + 0.01, 35 * ft + 0.01};
Physical Surface("deck") = {deck()};
Physical Surface("hangar_face") = {hangar_face()};
Physical Surface("ship") = {all()};
Physical Surface("ship") -= {deck(), hangar_face()};
