# The hangar case on a very coarse mesh, for the end-to-end test of rotorship-cfd
# (mesh generation, scatter, solver, snapshots, slices, probes, checkpoint, restart).
case:
  name: hangar-tiny
  description: rotor-free airwake of a 40 ft hangar (SFO, Lusardi 2006 Fig. 23, dimensions estimated), coarse mesh
atmosphere:
  density: 1.225 kg/m^3
  pressure: 101325 Pa
wind:
  speed: 16 kt
  from_direction: 270 deg      # from the West: blows toward +y (East)
  profile: uniform             # the paper neglects the boundary layer
coupling:
  duration: 0.3 s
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
    cell_size: 40 m
    refinement:
      - center: [0 m, 10 m, -8 m]      # the hangar, its near wake and both hover points
        half_size: [40 m, 50 m, 12 m]
        cell_size: 12 m
  boundaries:
    - {group: ground, type: slip-wall}
    - {group: hangar, type: slip-wall}
    - {group: west, type: inflow}
    - {group: east, type: outflow}
    - {group: north, type: far-field}
    - {group: south, type: far-field}
    - {group: top, type: far-field}
  output:
    progress_every: 10
    snapshot_interval: 0.1 s
    slice_interval: 0.1 s
    probe_interval: 0.01 s
    checkpoint_interval: 0.1 s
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
  airwake_database:
    lower: [-20 m, 5 m, -20 m]
    upper: [20 m, 45 m, -2 m]
    nx: 9
    ny: 9
    nz: 4
    interval: 0.05 s
    file: airwake.rsaw
