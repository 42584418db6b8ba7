# A tour of the office along its `office_tour` loop at walking-robot speed, the laser sweeping from slightly
# down (10 deg, to see desks and the floor) to 20 deg up (shelves, posters). Ends when the loop is done.
name: office_tour
world: office
robot: pioneer2at
seed: 1
duration_s: 400
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: sweep, sweep_from_deg: 10, sweep_to_deg: -20, rate_deg_s: 30}
# Odometry calibrated the way a Pioneer's firmware is (its effective skid-steer track): the simulated robot's
# wheels slip sideways in turns so it turns ~1.3x less than its wheels say (measured on the campus loop). With the
# robot file's raw values (nominal track, 1.8% left/right radius difference) the odometry ends 73 m / 89 deg
# off after the campus loop; with these it ends ~13 m / 22 deg off (4.7% of the distance).
sensors:
  odometry: {track_error: 0.33, scale_error_left: 0.01, scale_error_right: 0.0095}
outputs: {points_ply: true, scans: true}
