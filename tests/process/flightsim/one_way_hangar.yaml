# One-way test case: station keeping 100 ft East of the origin at 35 ft, facing
# a 16 kt West wind, flying through a synthetic airwake (make_airwake_db).
case: {name: flightsim-one-way-test}
wind: {speed: 16 kt, from_direction: 270 deg}
coupling: {mode: one-way, step: 0.01 s, duration: 2 s, airwake_database: airwake.rsaw}
flightsim:
  gross_weight: 16000 lb
  initial: {north: 0 ft, east: 100 ft, altitude: 35 ft, heading: 270 deg}
