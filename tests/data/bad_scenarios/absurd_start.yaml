name: absurd_start
world: ../scenarios/tiny_world.yaml
duration_s: 5
controller:
  velocity_script: [{duration_s: 1, v_mps: 0.2}]
start:
  x: 1e300
  y: 0
