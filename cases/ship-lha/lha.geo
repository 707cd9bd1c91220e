// An LHA-class ship (USS Tarawa, LHA-1) as two boxes, after
// ../../../shared/reference/geometry.md sections 2 and 4(b); every dimension
// labelled there [E] (estimated) is marked so here and in README.md.
// Frame: East-North-Up (X East, Y North, Z up), metres; origin at the
// waterline, on the centreline, at the stern; bow toward -X (West),
// starboard +Y (North). The case reads it with cfd.geometry.frame:
// east-north-up, which turns it into the Earth frame (x = Y, y = X, z = -Z).
SetFactory("OpenCASCADE");
ft = 0.3048;

length = 820 * ft;      // flight deck = length overall, 249.9 m [S: MW, WK1]
deck_width = 118.1 * ft; // flight deck width, 36.0 m [S: WK, GS]; the hull is as wide (4(b)'s box) [E]
draft = 26 * ft;        // 7.9 m [S: MW, WK1]; below the sea, cut away by the domain
deck_height = 60 * ft;  // flight deck above the waterline, 18.3 m [E: not found]

island_aft = 340 * ft;  // island 340-570 ft forward of the stern = 250-480 ft aft of the bow [E: not found]
island_fwd = 570 * ft;
island_inboard = 19 * ft;  // Y [19, 59.05] ft: outboard face on the starboard deck edge [E]
island_top = 130 * ft;     // 70 ft above the deck [E]

// Hull and flight deck: X [-length, 0], Y +-deck_width/2, Z [-draft, deck_height].
Box(1) = {-length, -deck_width / 2, -draft, length, deck_width, draft + deck_height};
hull() = Boundary{ Volume{1}; };
deck() = Surface In BoundingBox{-length - 1, -deck_width, deck_height - 0.01, 1, deck_width, deck_height + 0.01};

// Island, standing on the deck (its own volume: the cut removes the face they share).
Box(2) = {-island_fwd, island_inboard, deck_height, island_fwd - island_aft, deck_width / 2 - island_inboard,
          island_top - deck_height};
Physical Surface("deck") = {deck()};
Physical Surface("hull") = {hull()};
Physical Surface("hull") -= {deck()};
Physical Surface("island") = {Boundary{ Volume{2}; }};
