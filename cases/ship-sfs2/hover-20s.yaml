# The UH-60A station-keeping over the SFS2's flight deck in a 40 kt headwind
# (WOD 0), heading into the wind, the CG at the hangar's roof height (35 ft
# above the sea, 20 ft above the deck) over the deck's centre: the paper's
# hover-in-airwake study (Alpman et al. 2007, "Results for Hover in Hangar
# Airwake") on the benchmark frigate. The ship and the mesh are headwind.yaml's
# plus a 2 m rotor box; every choice and its label: README.md, "The hover over the deck".
#   tools/rotorship study cases/ship-sfs2/hover-20s.yaml --ranks 2   (none, one-way, two-way)
#   tools/rotorship run cases/ship-sfs2/hover-20s.yaml               (two-way)
#   build/cfd/mesh/rotorship-mesh cases/ship-sfs2/hover-20s.yaml
# Earth frame x North, y East, z down; the stern's waterline at the origin,
# the bow at y = -138.7 m (West), starboard North; the deck z = -4.572 m
# (15 ft), y -27.43..0 m; the hangar face y = -27.43 m, its roof z = -10.67 m.
case:
  name: ship-sfs2-hover-20s
  description: UH-60A station-keeping over the SFS2 deck, 40 kt headwind, workstation mesh, 20 s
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
  duration: 20 s            # coupled, after the trim time; the 20 s the hangar cases fly (hover.yaml: 5 s)
  trim_time: 2 s            # CFD time with the trim loads: 1.5 deck transits (27.4 m at 20.6 m/s), the rotor wake past the stern
  peer_timeout: 300 s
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
    cell_size: 12 m           # 40 ft, the script's far field [G] (headwind.yaml)
    refinement:
      - center: [0 m, -69 m, -6 m]     # the whole ship: 10 ft cells as the script's body, bow and sea [G]
        half_size: [12 m, 74 m, 8 m]
        cell_size: 3 m
      - center: [0 m, -15.2 m, -12.95 m]  # the script's wake box, 3 m where the script has 5 ft (headwind.yaml)
        half_size: [22.9 m, 45.7 m, 12.95 m]
        cell_size: 3 m
      - center: [0 m, -13 m, -13.25 m]  # the rotor (R = 8.18 m, hub z -12.37 m), the tail rotor (y -4.2 m), their wake to the deck
        half_size: [10 m, 13 m, 8.75 m]
        cell_size: 2 m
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
    # Blade segments (eq. 6), kernel_radius = max(one chord, 2 x the rotor region's 2 m cells)
    # (cases/hangar-coupled/README.md, "kernel_radius against the local cell size").
    - {name: main, model: blade-segments, kernel_radius: 4 m}
    - name: tail                          # a disk of the flight simulation's thrust; placed each step from its hub
      model: actuator-disk
      loading: flightsim-thrust
      hub_position: [0 m, -4.22 m, -12.61 m]
      shaft_axis: [1, 0, 0]               # to starboard (North) for heading 270; the flight sim sets it each step
      azimuth_reference: [0, 1, 0]        # aft (East)
      radius: 5.5 ft
      gaussian_width: 1.5 m               # as the hangar cases' on their 2 m rotor cells
      radial_stations: 5
      azimuth_stations: 12
  output:
    progress_every: 200
    snapshot_interval: 2 s
    slice_interval: 0.5 s
    probe_interval: 0.01 s
    checkpoint_interval: 2 s
    slices:
      - name: centre_plane                # vertical plane on the centreline through the hover point (the study's flow figure)
        origin: [0 m, -50 m, -0.2 m]
        u_axis: [0 m, 80 m, 0 m]
        v_axis: [0 m, 0 m, -30 m]
        nu: 161
        nv: 61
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
    nx: 13
    ny: 16
    nz: 9
    interval: 0.05 s
    file: airwake.rsaw
    after_trim: true                      # frames from the two-way run's spun-up time (coupling.trim_time) on
flightsim:
  gross_weight: 16000 lb
  # Over the deck's centre (27.43 m / 2 aft of the hangar face) at the roof's height, nose into the wind.
  initial: {north: 0 ft, east: -45 ft, altitude: 35 ft, heading: 270 deg}
  trajectory: {kind: station-keeping}
  output_interval: 0.05 s
