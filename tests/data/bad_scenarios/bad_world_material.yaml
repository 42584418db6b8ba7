name: bad_world_material
duration_s: 5
world: worlds/unknown_material.yaml
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
