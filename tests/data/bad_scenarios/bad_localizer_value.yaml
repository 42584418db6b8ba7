name: bad_localizer_value
world: ../scenarios/tiny_world.yaml
duration_s: 5
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.2}}
  init: {global: {}}
  converged: {max_spread_m: -0.5}
