# A mapping run for an MLS map from scans (`localizer.map.build: {kind: mls, source: scans, scenario:
# campus_mapping}`, docs/localizer.md): the campus main loop (~284 m) once at 0.6 m/s with the laser sweeping
# from 30 deg down to 45 deg up and back at 30 deg/s, so that the map has the ground as well as the facades,
# trunks and walls (campus_loop's sweep, COAG's level to 45 deg up, almost never sees the road surface; its map
# leaves the particles' height to chance: docs/active.md). No localizer: the scans are placed at the true poses.
name: campus_mapping
world: campus
robot: pioneer2at
seed: 1
duration_s: 720
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: sweep, sweep_from_deg: 30, sweep_to_deg: -45, rate_deg_s: 30}
outputs: {points_ply: false, scans: false}
