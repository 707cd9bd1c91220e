# UH-60A level flight at 80 kt heading North, no coupling: trim, then 10 s
# flying a straight waypoint path at the trim speed.
#   rotorship-flightsim cases/flightsim-hover/forward-80kt.yaml --mode none --out out/fwd80
case:
  name: flightsim-forward-80kt
  description: UH-60A, 16000 lb, 80 kt level flight at 500 ft, still air
coupling:
  mode: none
  step: 0.01 s
  duration: 10 s
flightsim:
  gross_weight: 16000 lb
  initial:
    altitude: 500 ft
    heading: 0 deg
  trim:
    ground_speed: 80 kt
    track: 0 deg
  trajectory:
    kind: waypoints
    waypoints:
      - {time: 0 s, north: 0 ft, east: 0 ft, altitude: 500 ft, heading: 0 deg}
      - {time: 10 s, north: 1350.2 ft, east: 0 ft, altitude: 500 ft, heading: 0 deg}
