name: bad_expectation
world: ../scenarios/tiny_world.yaml
duration_s: 5
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.2}}
  init: {tracking: {}}
expect:
  position_error_mean_m: {maximum: 0.3}
