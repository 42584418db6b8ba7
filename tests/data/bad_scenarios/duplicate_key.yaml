name: duplicate_key
world: ../scenarios/tiny_world.yaml
duration_s: 2
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
duration_s: 7
