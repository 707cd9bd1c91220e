# cases/ship-lha's ship with a boundary naming a group lha.geo does not have:
# tools/rotorship check refuses it, naming the geometry file and its groups.
case: {name: ship-bad-group}
ship: {heading: 270 deg}
wind: {speed: 30 kt}
coupling: {duration: 1 s}
cfd:
  domain: {x: [-250 m, 200 m], y: [-450 m, 300 m], height: 150 m}
  geometry: {file: ../../../cases/ship-lha/lha.geo, frame: east-north-up}
  mesh: {cell_size: 60 m}
  boundaries:
    - {group: ground, type: slip-wall}
    - {group: deck, type: slip-wall}
    - {group: hull, type: slip-wall}
    - {group: superstructure, type: slip-wall}
    - {group: west, type: far-field}
    - {group: east, type: far-field}
    - {group: north, type: far-field}
    - {group: south, type: far-field}
    - {group: top, type: far-field}
flightsim:
  initial: {altitude: 75 ft}
