name: bad_mixture_phi
world: ../scenarios/tiny_world.yaml
duration_s: 5
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.2}}
  algorithm:
    kind: mixture
    mixture: {phi: 1.0}
  init: {global: {}}
