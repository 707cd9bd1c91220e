# Verification of the actuator disk (paper eq. 5) in the limit where it and
# blade-element momentum theory should agree: a lightly loaded rotor in axial
# flight, far from the ground. The Table 1 rotor's radius, speed, blades,
# chord and section (../hover-rotor/README.md) with a -16 deg linear twist
# (UH-60A-like) at theta_0.75 = 10 deg, climbing at 20 m/s: the induced
# velocity (about 6 m/s) is a third of the climb speed, and with this twist our
# annular and uniform-inflow BEMT agree to 0.5 % (README.md). The shaft points
# North, into a 20 m/s wind from the North, so the air passes through the disk
# against the thrust as in a climb. Hub 30 m (4.3 R) above the slip-wall ground.
# Mesh size: medium, refinement cell 0.55 m round the disk and its wake, Gaussian width 1.5 m,
# 20 x 36 load bins; 1.5 s simulated (CT is steady to 0.1 % from 0.5 s on the coarser meshes).
case:
  name: climb-rotor-medium
  description: twisted rotor in 20 m/s axial climb (uniform-inflow limit), medium mesh
atmosphere:
  density: 1.225 kg/m^3
  pressure: 101325 Pa
wind:
  speed: 20 m/s
  from_direction: 0 deg
  profile: uniform
coupling:
  mode: none
  duration: 1.5 s
cfd:
  cfl: 0.9
  boundaries:
    - {group: ground, type: slip-wall}
    - {group: north, type: inflow}
    - {group: south, type: outflow}
    - {group: west, type: far-field}
    - {group: east, type: far-field}
    - {group: top, type: far-field}
  output:
    progress_every: 100
    snapshot_interval: 0 s
    slice_interval: 0 s
    checkpoint_interval: 0 s
  domain:
    x: [-63 m, 35 m]
    y: [-35 m, 35 m]
    height: 60 m
  mesh:
    cell_size: 5 m
    refinement:
      - center: [-10 m, 0 m, -30 m]   # the disk (x = 0) and 3 R of its wake (-x)
        half_size: [13 m, 9 m, 9 m]
        cell_size: 0.55 m
  rotors:
    - name: main
      model: actuator-disk
      loading: blade-element
      hub_position: [0 m, 0 m, -30 m]
      shaft_axis: [1, 0, 0]
      azimuth_reference: [0, 0, 1]
      rotation_sense: counterclockwise
      radius: 7 m
      root_cutout: 0 m
      blades: 4
      chord: 1.003 m
      twist: -16 deg
      rotor_speed: 33 rad/s
      collective: 10 deg
      lift_slope: 5.73
      zero_lift_angle: -2 deg
      drag0: 0.008
      tip_loss: true
      gaussian_width: 1.5 m      # the same disk thickness on every mesh (../hover-rotor/README.md)
      radial_stations: 20
      azimuth_stations: 36
