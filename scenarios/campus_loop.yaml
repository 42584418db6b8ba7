# The campus main loop (~284 m) once at 0.6 m/s with the laser sweeping continuously upwards from level to
# 45 deg up and back, as in COAG (30 deg/s: one up-and-down cycle every ~3.2 s, i.e. every ~2 m driven).
# The run ends when the loop is done (about 8 minutes of simulated time); duration_s is a safety cap.
name: campus_loop
world: campus
robot: pioneer2at
seed: 1
duration_s: 720
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: sweep, sweep_from_deg: 0, sweep_to_deg: -45, rate_deg_s: 30}
outputs: {points_ply: true, scans: true, scans_csv: false}
