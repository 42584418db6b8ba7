name: missing_world_file
duration_s: 5
world: ../scenarios/no_such_world.yaml
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
