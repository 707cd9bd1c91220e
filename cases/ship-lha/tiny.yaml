# The approach case in miniature, for CI (tests/process/coupled): the LHA of
# approach.yaml on a very coarse mesh (60 m far field, 20 m at the ship, 8 m
# over spot 8), 0.02 s of trim flow and 5 coupled steps (0.05 s) two-way,
# hovering 15 ft over spot 8. It checks the plumbing (the geometry file's
# mesh, the ship's wind, the two-way exchange), not the physics.
#   tools/rotorship run cases/ship-lha/tiny.yaml
case:
  name: ship-lha-tiny
  description: UH-60A approach to LHA spot 8, 30 kt at 30 deg wind over the deck, tiny mesh (CI)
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
  duration: 0.05 s
  trim_time: 0.02 s
  peer_timeout: 60 s
cfd:
  cfl: 0.9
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
    cell_size: 60 m
    refinement:
      - center: [-10 m, -125 m, -20 m]
        half_size: [40 m, 140 m, 22 m]
        cell_size: 20 m
      - {center: [-9.1 m, -50.3 m, -22.9 m], half_size: [12 m, 12 m, 8 m], cell_size: 8 m}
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
    - {name: main, model: blade-segments, kernel_radius: 8 m}   # one cell: plumbing
    - name: tail
      model: actuator-disk
      loading: flightsim-thrust
      hub_position: [-30 ft, -165 ft, -75 ft]
      shaft_axis: [1, 0, 0]               # to starboard (North) for heading 270; the flight sim sets it each step
      azimuth_reference: [0, 1, 0]        # aft (East)
      radius: 5.5 ft
      gaussian_width: 4 m
      radial_stations: 5
      azimuth_stations: 12
  output:
    progress_every: 1
    snapshot_interval: 0 s
    slice_interval: 0.05 s
    probe_interval: 0.01 s
    checkpoint_interval: 0 s
    slices:
      - name: spot8_plane                 # vertical plane along the approach track through spot 8 (paper Fig. 22)
        origin: [-115.2 m, 55.8 m, -0.5 m]
        u_axis: [141.4 m, -141.4 m, 0 m]
        v_axis: [0 m, 0 m, -60 m]
        nu: 41
        nv: 13
    probes:
      - {name: spot8_hover, position: [-30 ft, -165 ft, -75 ft]}
      - {name: approach_start, position: [-326.98 ft, 131.98 ft, -110 ft]}
      - {name: upstream, position: [-100 m, -400 m, -30 m]}
  airwake_database:                       # written by the rotor-free run that one-way mode needs
    lower: [-120 m, -75 m, -45 m]
    upper: [15 m, 60 m, -18.6 m]         # above the deck (z = -18.29 m): no point inside the ship
    nx: 8
    ny: 8
    nz: 4
    interval: 0.01 s          # trim_time is a multiple of it
    file: airwake.rsaw
    after_trim: true
flightsim:
  gross_weight: 16000 lb
  # Station keeping 15 ft over spot 8 (the approach's end): in hover the thrust the CFD spreads
  # at step 0 is the trim's, which the CI test checks (in the approach's 25 kt the blade loads
  # vary round the azimuth, and the first step's sum is not the trim's mean).
  initial: {north: -30 ft, east: -165 ft, altitude: 75 ft, heading: 270 deg}
  trajectory: {kind: station-keeping}
  output_interval: 0.01 s
