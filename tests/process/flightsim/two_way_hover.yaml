# Two-way test case: hover OGE, 1 s, against tests/process/flightsim/fake_cfd_peer.
case: {name: flightsim-two-way-test}
coupling: {mode: two-way, step: 0.01 s, duration: 1 s, peer_timeout: 30 s}
flightsim:
  gross_weight: 16000 lb
  initial: {altitude: 500 ft, heading: 0 deg}
