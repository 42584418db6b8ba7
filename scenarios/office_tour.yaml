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
outputs: {points_ply: true, scans: true}
