# Stop every 2 m along the square for one upward tilt sweep.
name: stop_scan_go
world: tiny_world.yaml
seed: 11
duration_s: 30
controller:
  stop_scan_go: {path: square, speed_mps: 0.5, every_m: 2.0, loop: true, laps: 1}
pan_tilt: {mode: sweep, sweep_from_deg: 0, sweep_to_deg: -45, rate_deg_s: 45}
outputs: {points_ply: false, scans: false}
