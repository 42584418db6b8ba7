name: map_too_fine
world: worlds/wide_world.yaml
duration_s: 5
controller:
  velocity_script: [{duration_s: 1, v_mps: 0.2}]
localizer:
  map:
    build: {kind: mls, source: geometry, cell_m: 0.02}
