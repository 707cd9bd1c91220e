# The hover case (hover.yaml) in miniature, for CI (tests/process/coupled): the
# SFS2 on a very coarse mesh (40 m far field, 12 m at the ship, 6 m round the
# rotor), 0.02 s of trim flow and 5 coupled steps (0.05 s) two-way, with
# hover.yaml's fast numerics (CFL 1.8, ssp-rk4-3, the step-length mesh). It
# checks the plumbing (the geometry file's mesh with the opt-ins, the ship's
# wind, the two-way exchange, the thrust the CFD spreads), not the physics.
#   tools/rotorship run cases/ship-sfs2/tiny-hover.yaml
case:
  name: ship-sfs2-tiny-hover
  description: UH-60A station-keeping over the SFS2 deck, 40 kt headwind, tiny mesh (CI)
atmosphere:
  density: 1.225 kg/m^3
  pressure: 101325 Pa
ship:
  heading: 270 deg          # bow West
  wind_over_deck: 0 deg     # headwind: the flow along the ship, bow to stern (+y)
wind:
  speed: 40 kt              # [E] the rotor-free headwind.yaml's speed; the rotor wake clears the deck at it (README.md)
  profile: uniform
coupling:
  mode: two-way
  step: 0.01 s
  duration: 0.05 s
  trim_time: 0.02 s
  peer_timeout: 60 s
cfd:
  cfl: 1.8                  # the fast numerics opt-in (bench/README.md, "All levers together")
  scheme:
    order: 2
    limiter: true
    time_integrator: ssp-rk4-3
  domain:
    x: [-100 m, 100 m]
    y: [-250 m, 300 m]
    height: 80 m
  geometry:
    file: sfs2.geo
    frame: east-north-up
  mesh:
    optimize: step-length
    cell_size: 40 m
    refinement:
      - center: [0 m, -69 m, -6 m]     # the whole ship
        half_size: [12 m, 74 m, 8 m]
        cell_size: 12 m
      - center: [0 m, -13 m, -13.25 m]  # the rotor and the tail rotor
        half_size: [10 m, 13 m, 8.75 m]
        cell_size: 6 m
  boundaries:
    - {group: ground, type: slip-wall}   # the sea
    - {group: deck, type: slip-wall}
    - {group: hangar_face, type: slip-wall}
    - {group: ship, type: slip-wall}
    - {group: west, type: inflow}
    - {group: east, type: outflow}
    - {group: north, type: far-field}
    - {group: south, type: far-field}
    - {group: top, type: far-field}
  rotors:
    - {name: main, model: blade-segments, kernel_radius: 6 m}   # one cell: plumbing, not the README's rule
    - name: tail                          # a disk of the flight simulation's thrust; placed each step from its hub
      model: actuator-disk
      loading: flightsim-thrust
      hub_position: [0 m, -4.22 m, -12.61 m]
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
      - name: centre_plane                # vertical plane on the centreline through the hover point (the study's flow figure)
        origin: [0 m, -50 m, -0.2 m]
        u_axis: [0 m, 80 m, 0 m]
        v_axis: [0 m, 0 m, -30 m]
        nu: 41
        nv: 16
    probes:
      - {name: hover_point, position: [0 m, -13.72 m, -10.67 m]}   # the CG's point; headwind.yaml's over_deck
      - {name: upstream, position: [0 m, -230 m, -20 m]}
      # 1 m above the deck on the centreline at 1/4, 1/2 and 3/4 of the deck aft of the hangar face (headwind.yaml)
      - {name: deck_quarter, position: [0 m, -20.57 m, -5.572 m]}
      - {name: deck_half, position: [0 m, -13.72 m, -5.572 m]}
      - {name: deck_three_quarter, position: [0 m, -6.86 m, -5.572 m]}
  airwake_database:                       # written by the rotor-free run that one-way mode needs
    # The main disk (y -22.3..-6.0 m, x +-8.2 m) and the tail rotor (y -4.2 m) with 3-4 m of
    # excursion; aft of the hangar face (y -27.43 m) and above the deck (z -4.572 m): no
    # point inside the ship.
    lower: [-12 m, -27 m, -20 m]
    upper: [12 m, 3 m, -5 m]
    nx: 5
    ny: 6
    nz: 4
    interval: 0.01 s          # trim_time is a multiple of it
    file: airwake.rsaw
    after_trim: true                      # frames from the two-way run's spun-up time (coupling.trim_time) on
flightsim:
  gross_weight: 16000 lb
  # hover.yaml's point: in the hover the thrust the CFD spreads at step 0 is the trim's, which the CI test checks.
  initial: {north: 0 ft, east: -45 ft, altitude: 35 ft, heading: 270 deg}
  trajectory: {kind: station-keeping}
  output_interval: 0.01 s
