name: huge_object
duration_s: 5
world: worlds/huge_object.yaml
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
