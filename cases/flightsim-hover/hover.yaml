# UH-60A hover out of ground effect at sea level, no coupling: trim, then 20 s
# of station keeping by the pilot model. Run:
#   rotorship-flightsim cases/flightsim-hover/hover.yaml --mode none --out out/hover
case:
  name: flightsim-hover
  description: UH-60A, 16000 lb, hover at 500 ft, still air, Pitt-Peters inflow
coupling:
  mode: none
  step: 0.01 s
  duration: 20 s
flightsim:
  gross_weight: 16000 lb
  initial:
    north: 0 ft
    east: 0 ft
    altitude: 500 ft
    heading: 0 deg
