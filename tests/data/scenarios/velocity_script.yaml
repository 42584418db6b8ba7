# Drive straight, turn on the spot, drive again: for odometry drift and the velocity-script controller.
name: velocity_script
world: tiny_world.yaml
seed: 3
duration_s: 20
start: {x: -5, y: 0, yaw_deg: 0}
controller:
  velocity_script:
    - {duration_s: 4, v_mps: 0.5}
    - {duration_s: 3, omega_deg_s: 30}
    - {duration_s: 4, v_mps: 0.5}
pan_tilt: {mode: fixed, tilt_deg: 10}
