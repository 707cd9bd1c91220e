# Rotor-free airwake of the 40 ft hangar in a 16 kt wind from West to East
# (paper "Results for Hover in Hangar Airwake"), coarse: runs 20 s of simulated
# time on 2 cores well inside an hour. Geometry estimated as in README.md.
#   mpirun -np 2 rotorship-cfd cases/hangar/coarse.yaml --standalone --out out/hangar-coarse
# Earth frame x North, y East, z down; ground z = 0; the hangar's downwind
# (east) face is y = 0; the hover points are at x = 0, y = 100 ft and 50 ft.
case:
  name: hangar-coarse
  description: rotor-free airwake of a 40 ft hangar (SFO, Lusardi 2006 Fig. 23, dimensions estimated), coarse mesh
atmosphere:
  density: 1.225 kg/m^3
  pressure: 101325 Pa
wind:
  speed: 16 kt
  from_direction: 270 deg      # from the West: blows toward +y (East)
  profile: uniform             # the paper neglects the boundary layer
coupling:
  duration: 20 s
cfd:
  cfl: 0.9
  scheme:
    order: 2
    limiter: true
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
    cell_size: 20 m
    refinement:
      - center: [0 m, 10 m, -8 m]      # the hangar, its near wake and both hover points
        half_size: [40 m, 50 m, 12 m]
        cell_size: 5 m
  boundaries:
    - {group: ground, type: slip-wall}
    - {group: hangar, type: slip-wall}
    - {group: west, type: inflow}
    - {group: east, type: outflow}
    - {group: north, type: far-field}
    - {group: south, type: far-field}
    - {group: top, type: far-field}
  output:
    progress_every: 100
    snapshot_interval: 2 s
    slice_interval: 0.5 s
    probe_interval: 0.01 s
    checkpoint_interval: 5 s
    slices:
      - name: centre_plane     # vertical East-West plane through the hangar centre (paper Figs. 11, 16)
        origin: [0 m, -80 m, -0.5 m]
        u_axis: [0 m, 200 m, 0 m]
        v_axis: [0 m, 0 m, -40 m]
        nu: 201
        nv: 41
    probes:
      - {name: hover_100ft, position: [0 m, 100 ft, -35 ft]}
      - {name: hover_50ft, position: [0 m, 50 ft, -22 ft]}
      - {name: upstream, position: [0 m, -100 m, -20 m]}
  airwake_database:           # the one-way database for rotorship-flightsim (coupling.mode: one-way)
    lower: [-20 m, 0 m, -25 m] # around both hover points, ground to 25 m up
    upper: [20 m, 50 m, -1 m]
    nx: 21
    ny: 26
    nz: 13
    interval: 0.05 s
    file: airwake.rsaw
