# Three deliberate mistakes, one per program section (see CMakeLists.txt).
case: {name: x}
coupling: {duration: 3 s, mode: twoway}
cfd: {cfl: 0.9, boundaries: [{group: ground, type: wall}]}
flightsim: {gross_weight: 16000 kg}
