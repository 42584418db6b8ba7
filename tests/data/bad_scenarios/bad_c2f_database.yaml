name: bad_c2f_database
world: ../scenarios/tiny_world.yaml
duration_s: 5
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.2}}
  algorithm:
    kind: c2f
    c2f: {database: /nonexistent/place.simplace}
  init: {global: {}}
