# A case whose wind.profile is not one of uniform, power-law, log-law: both
# programs must refuse it, naming the key and the value (they share one reader,
# coupling/wind/wind_keys.cpp, and one schema entry).
case:
  name: unknown-wind-profile
wind:
  speed: 10 kt
  from_direction: 270 deg
  profile: sheared
coupling:
  mode: none
  step: 0.01 s
  duration: 0.1 s
flightsim:
  gross_weight: 16000 lb
  initial:
    altitude: 500 ft
