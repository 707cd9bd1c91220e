# Mesh of the paper-size hangar case (paper "Results for Hover in Hangar Airwake";
# geometry estimated in shared/reference/geometry.md section 1): 1.35M cells (the paper: 1,350,926).
#   rotorship-mesh cfd/mesh/examples/hangar_paper.yaml --threads 2
# Earth frame x North, y East, z down; the 16 kt wind blows toward +y; the
# hangar's downwind (east) face is y = 0; hover points at x = 0,
# y = 100 ft (30.48 m) and 50 ft (15.24 m), 35 ft and 22 ft up (z < 0).
case:
  name: hangar-paper-mesh
  description: mesh keys of the paper-size hangar case (rotorship-mesh example)
coupling:
  duration: 20 s
wind:
  speed: 16 kt
  from_direction: 270 deg
cfd:
  domain:
    x: [-150 m, 150 m]
    y: [-150 m, 300 m]
    height: 100 m
  boxes:
    - group: hangar
      x: [-100 ft, 100 ft]     # 200 ft North-South, broadside to the wind
      y: [-120 ft, 0 ft]       # 120 ft East-West
      height: 40 ft
  mesh:
    cell_size: 12 m
    target_cells: 1350926      # every size scaled by one factor (about 0.45)
    refinement:
      - center: [0 m, 0 m, -8 m]       # the hangar and its near wake
        half_size: [40 m, 50 m, 12 m]
        cell_size: 2.5 m
      - center: [0 m, 22 m, -8 m]      # both hover points, rotor (R = 8.2 m) and its wake to the ground
        half_size: [12 m, 16 m, 8 m]
        cell_size: 1.25 m
