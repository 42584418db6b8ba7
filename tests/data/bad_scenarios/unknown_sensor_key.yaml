name: unknown_sensor_key
world: ../scenarios/tiny_world.yaml
duration_s: 5
controller:
  waypoints: {points: [[0, 0], [1, 0]]}
sensors:
  laser:
    range_noise_m: 0.01
    wobble_hz: 3
