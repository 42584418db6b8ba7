name: unknown_world_name
duration_s: 5
world: atlantis
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
