# The paper's ship case (Alpman et al. 2007, "Results for Approach to the
# LHA"): the UH-60A flies the last 24 s of an approach to landing spot 8 of an
# LHA-class ship, bow West, in a steady 30 kt wind over the deck at 30 deg,
# fully coupled. Paper size (the paper's mesh had 854,072 tets; a cluster job):
# approach.yaml with the cell sizes x0.383 (the far field x0.51); the ship,
# the path and every estimate are in README.md.
#   tools/rotorship run cases/ship-lha/approach-paper.yaml              (two-way)
#   tools/rotorship run cases/ship-lha/approach-paper.yaml --mode none  (Pitt-Peters, steady wind)
#   tools/rotorship study cases/ship-lha/approach-paper.yaml
#   build/cfd/mesh/rotorship-mesh cases/ship-lha/approach-paper.yaml    (the mesh and its groups)
# Earth frame x North, y East, z down; the sea is z = 0; the ship's stern at
# y = 0, its bow at y = -249.9 m, starboard North (lha.geo is built
# East-North-Up with its origin at the stern, on the centreline, at the waterline).
case:
  name: ship-lha-approach-paper
  description: UH-60A approach to LHA spot 8, 30 kt at 30 deg wind over the deck, paper-size mesh (about 854k tets), for a cluster
atmosphere:
  density: 1.225 kg/m^3
  pressure: 101325 Pa
ship:
  heading: 270 deg          # bow West (the paper)
  wind_over_deck: 30 deg    # + from the starboard bow (Green 30): the wind from 300 deg true; see README.md
wind:
  speed: 30 kt              # over the deck: the ship is at rest in the CFD's frame
  profile: uniform
coupling:
  mode: two-way
  step: 0.01 s
  duration: 24 s
  trim_time: 20 s           # CFD time with the trim loads: the airwake of a 250 m ship needs a flow-through (250 m at 15 m/s: 16 s)
  peer_timeout: 300 s
cfd:
  time_step: 0.1 ms          # the paper's step (its 10,000 iterations per second); as filed, the paper's numerics.
  # The fast opt-ins of approach.yaml (cfl: 1.8, time_integrator: ssp-rk4-3, mesh.optimize:
  # step-length, no time_step) run the same mesh at a larger stable step: bench/README.md.
  scheme:
    order: 2
    limiter: true
  domain:
    x: [-250 m, 200 m]
    y: [-450 m, 300 m]
    height: 150 m
  geometry:
    file: lha.geo
    frame: east-north-up
  mesh:
    cell_size: 15.3 m
    refinement:
      - center: [-10 m, -125 m, -20 m]  # the ship and its near wake toward the port quarter
        half_size: [40 m, 140 m, 22 m]
        cell_size: 2.3 m
      # the approach path, start (-99.7, 40.2, -33.5) m to the hover over spot 8 (-9.1, -50.3, -22.9) m
      - {center: [-99.7 m, 40.2 m, -33.5 m], half_size: [16 m, 16 m, 10 m], cell_size: 1.15 m}
      - {center: [-77.0 m, 17.6 m, -30.9 m], half_size: [16 m, 16 m, 10 m], cell_size: 1.15 m}
      - {center: [-54.4 m, -5.0 m, -28.2 m], half_size: [16 m, 16 m, 10 m], cell_size: 1.15 m}
      - {center: [-31.8 m, -27.7 m, -25.5 m], half_size: [16 m, 16 m, 10 m], cell_size: 1.15 m}
      - {center: [-9.1 m, -50.3 m, -22.9 m], half_size: [16 m, 16 m, 8 m], cell_size: 1.15 m}
  boundaries:
    - {group: ground, type: slip-wall}   # the sea
    - {group: deck, type: slip-wall}
    - {group: hull, type: slip-wall}
    - {group: island, type: slip-wall}
    - {group: west, type: far-field}     # an oblique wind: in and out through the sides
    - {group: east, type: far-field}
    - {group: north, type: far-field}
    - {group: south, type: far-field}
    - {group: top, type: far-field}
  rotors:
    # Blade segments (eq. 6) with a kernel of about two of the path's 1.15 m cells
    # (cases/hangar-coupled/hover-100ft.yaml gives the reason for a kernel wider than the paper's).
    - {name: main, model: blade-segments, kernel_radius: 2.3 m}
    - name: tail
      model: actuator-disk
      loading: flightsim-thrust
      hub_position: [-326.98 ft, 131.98 ft, -110 ft]
      shaft_axis: [1, 0, 0]               # to starboard (North) for heading 270; the flight sim sets it each step
      azimuth_reference: [0, 1, 0]        # aft (East)
      radius: 5.5 ft
      gaussian_width: 1.5 m
      radial_stations: 5
      azimuth_stations: 12
  output:
    progress_every: 200
    snapshot_interval: 4 s
    slice_interval: 1 s
    probe_interval: 0.01 s
    checkpoint_interval: 10 s
    slices:
      - name: spot8_plane                 # vertical plane along the approach track through spot 8 (paper Fig. 22)
        origin: [-115.2 m, 55.8 m, -0.5 m]
        u_axis: [141.4 m, -141.4 m, 0 m]
        v_axis: [0 m, 0 m, -60 m]
        nu: 201
        nv: 61
    probes:
      - {name: spot8_hover, position: [-30 ft, -165 ft, -75 ft]}
      - {name: approach_start, position: [-326.98 ft, 131.98 ft, -110 ft]}
      - {name: upstream, position: [-100 m, -400 m, -30 m]}
  airwake_database:                       # written by the rotor-free run that one-way mode needs
    lower: [-120 m, -75 m, -45 m]
    upper: [15 m, 60 m, -18.6 m]         # above the deck (z = -18.29 m): no point inside the ship
    nx: 28
    ny: 28
    nz: 9
    interval: 0.1 s
    file: airwake.rsaw
    after_trim: true
flightsim:
  gross_weight: 16000 lb
  # The start of the approach (it must be; the trajectory checks it): 420 ft from the hover
  # point on the 45 deg line from the port quarter, 110 ft up (50 ft above the deck), at 25 kt.
  initial: {north: -326.985 ft, east: 131.985 ft, altitude: 110 ft, heading: 270 deg}
  trim: {ground_speed: 24.884 kt, track: 315 deg}
  trajectory:
    kind: approach
    approach:
      hover: {north: -30 ft, east: -165 ft, altitude: 75 ft}   # 15 ft over spot 8 (deck at 60 ft)
      from_bearing: 135 deg      # from the port quarter (South-East of the spot; the bow is West)
      distance: 420 ft
      start_height: 35 ft
      deceleration_time: 20 s
      letdown: 8 ft              # the CG 7 ft over the deck at 24 s [E]: wheels about on it (no landing gear is modelled)
      letdown_time: 4 s
      heading: 270 deg
  output_interval: 0.05 s
