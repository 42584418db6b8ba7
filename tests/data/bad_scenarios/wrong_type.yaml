name: wrong_type
world: ../scenarios/tiny_world.yaml
duration_s: a while
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
