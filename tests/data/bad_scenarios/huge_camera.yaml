name: huge_camera
world: ../scenarios/tiny_world.yaml
duration_s: 5
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
sensors:
  camera:
    enabled: true
    width: 100000
