name: huge_beams
world: ../scenarios/tiny_world.yaml
duration_s: 5
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
sensors:
  laser:
    beams: 100000000
