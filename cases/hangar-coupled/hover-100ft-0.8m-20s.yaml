# The paper's first coupled case (Alpman et al. 2007, "Results for Hover in
# Hangar Airwake"): the UH-60A station-keeping 100 ft downwind of the 40 ft
# hangar at about 35 ft, in a 16 kt wind from West to East, fully coupled:
# the CFD carries the rotor's blade loads (eq. 6) and the tail-rotor disk, the
# flight simulation flies in the CFD's velocities. The mesh series' 0.8 m step over the paper's 20 s: the
# hangar mesh of cases/hangar/coarse.yaml refined to 0.8 m around the rotor, kernel_radius
# 1.6 m by the series' rule (README.md: twice the rotor-region cell size, never below one chord).
#   tools/rotorship run cases/hangar-coupled/hover-100ft-0.8m-20s.yaml            (two-way)
#   tools/rotorship run cases/hangar-coupled/hover-100ft-0.8m-20s.yaml --mode one-way
#   tools/rotorship run cases/hangar-coupled/hover-100ft-0.8m-20s.yaml --mode none
# Earth frame x North, y East, z down; ground z = 0; the hangar's downwind
# face is y = 0 (cases/hangar/README.md has the geometry and its estimates).
case:
  name: hangar-100ft-0.8m-20s
  description: UH-60A hover 100 ft downwind of a 40 ft hangar, 16 kt westerly, 0.8 m rotor-region mesh (the mesh series), 20 s as the paper
atmosphere:
  density: 1.225 kg/m^3
  pressure: 101325 Pa
wind:
  speed: 16 kt
  from_direction: 270 deg
  profile: uniform
coupling:
  mode: two-way
  step: 0.01 s
  duration: 20 s           # as the paper flies it; the 5 s window of the series is hover-100ft-0.8m.yaml
  trim_time: 2 s           # CFD time with the trim loads: the rotor wake reaches the ground and the hangar's flow settles
  peer_timeout: 300 s
cfd:
  # The series' numerics, the same on every size (2 m: hover-*-2m.yaml): the fast opt-ins of
  # bench/README.md "All levers together" (3.05x on the 2 m case). Four-stage SSP RK at CFL 1.8
  # and the mesh relocated so its worst cells no longer set the step. They make the 0.8 m step
  # affordable here; README.md "The mesh series" sets the 2 m step with them beside it without.
  cfl: 1.8
  scheme:
    order: 2
    limiter: true
    time_integrator: ssp-rk4-3
  domain:
    x: [-150 m, 150 m]
    y: [-150 m, 300 m]
    height: 100 m
  boxes:
    - group: hangar
      x: [-100 ft, 100 ft]
      y: [-120 ft, 0 ft]
      height: 40 ft
  mesh:
    optimize: step-length
    cell_size: 20 m
    refinement:
      - center: [0 m, 10 m, -8 m]       # the hangar, its near wake and both hover points
        half_size: [40 m, 50 m, 12 m]
        cell_size: 5 m
      - center: [0 m, 100 ft, -10 m]    # the rotor (R = 8.18 m), its wake to the ground
        half_size: [11 m, 11 m, 10 m]
        cell_size: 0.8 m
  boundaries:
    - {group: ground, type: slip-wall}
    - {group: hangar, type: slip-wall}
    - {group: west, type: inflow}
    - {group: east, type: outflow}
    - {group: north, type: far-field}
    - {group: south, type: far-field}
    - {group: top, type: far-field}
  rotors:
    # Blade segments (eq. 6). The paper's kernel (1 % one chord, 0.53 m, away) needs cells
    # well under a chord; on 2 m cells (cube root of the tet volume about 1.44 m) it would put each
    # segment's force into one cell, and the velocity sampled at the segment would read that
    # cell's own forced flow. On the 100 ft workstation case (1.5 s coupled) that gave a mean
    # inflow ratio of 0.060 against 0.050 with kernel_radius 4 m (Pitt-Peters trim: 0.046), and
    # blade thrust changing by a median 3,350 lbf between 0.05 s outputs against 410 lbf.
    - {name: main, model: blade-segments, kernel_radius: 1.6 m}   # 2 x the 0.8 m cells (README.md)
    - name: tail                          # a disk of the flight simulation's thrust; placed each step from its hub
      model: actuator-disk
      loading: flightsim-thrust
      hub_position: [0 m, 100 ft, -35 ft]
      shaft_axis: [0, 1, 0]
      radius: 5.5 ft
      gaussian_width: 1.5 m
      radial_stations: 5
      azimuth_stations: 12
  output:
    progress_every: 100
    snapshot_interval: 1 s
    slice_interval: 0.5 s
    probe_interval: 0.01 s
    checkpoint_interval: 5 s
    slices:
      - name: centre_plane                # vertical East-West plane through the hangar centre (paper Figs. 11, 16)
        origin: [0 m, -80 m, -0.5 m]
        u_axis: [0 m, 200 m, 0 m]
        v_axis: [0 m, 0 m, -40 m]
        nu: 201
        nv: 41
    probes:
      - {name: hover_100ft, position: [0 m, 100 ft, -35 ft]}
      - {name: upstream, position: [0 m, -100 m, -20 m]}
  airwake_database:                       # written by the rotor-free run that one-way mode needs
    lower: [-20 m, 0 m, -25 m]
    upper: [20 m, 50 m, -1 m]
    nx: 21
    ny: 26
    nz: 13
    interval: 0.05 s
    file: airwake.rsaw
    after_trim: true                      # frames from the two-way run's spun-up time (coupling.trim_time) on
flightsim:
  gross_weight: 16000 lb
  initial: {north: 0 ft, east: 100 ft, altitude: 35 ft, heading: 270 deg}
  trajectory: {kind: station-keeping}
  output_interval: 0.05 s
