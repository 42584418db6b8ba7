# A short closed-loop run for the runner tests: 3 s around the square path with a continuous tilt sweep.
name: short_drive
world: tiny_world.yaml
seed: 7
duration_s: 3.0
controller:
  waypoints: {path: square, speed_mps: 0.5}
pan_tilt: {mode: sweep, sweep_from_deg: 0, sweep_to_deg: -45, rate_deg_s: 60}
sensors:
  laser: {range_noise_m: 0.02, dropout_probability: 0.01}
outputs: {points_ply: true, scans: true, scans_csv: false}
