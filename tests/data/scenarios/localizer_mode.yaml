# The pan/tilt unit follows the localizer's sensing requests; the reserved sections are kept for their parser.
name: localizer_mode
world: tiny_world.yaml
seed: 5
duration_s: 2.0
start: {x: 0, y: 0, yaw_deg: 90}
controller:
  velocity_script:
    - {duration_s: 2, v_mps: 0.3}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false}
localizer:
  anything: {goes: here}
expect:
  position_error_mean_m: {max: 0.3}
