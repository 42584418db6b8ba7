# A small campus for the fuzz seeds (scripts/fuzz world_loader): the constructs of worlds/campus.yaml on a 30 x 24 m
# procedural terrain (octaves, slope limit, paths flattened), a building with eaves and an upper floor, a bridge,
# a wall, a pole and scattered trees, so that one load takes a fraction of the full campus's time.
name: small_campus
seed: 5
materials:
  - {name: grass, texture: grass, texture_scale_m: 2.0}
  - {name: brick}
  - {name: roof_tile}
  - {name: bark}
  - {name: foliage}
  - {name: steel}
terrain:
  material: grass
  procedural:
    size: [30, 24]
    cell_m: 0.5
    seed: 3
    octaves: [{wavelength_m: 20, amplitude_m: 1.5}, {wavelength_m: 6, amplitude_m: 0.2}]
    max_slope_deg: 15
    flatten_paths: {margin_m: 1.0, blend_m: 4, smooth_m: 4, max_slope_deg: 6}
paths:
  - {name: loop, points: [[-10, -8], [10, -8], [10, 8], [-10, 8]], closed: true, width_m: 2.0}
objects:
  - {kind: building, name: b1, material: brick, xy: [0, 0], rpy_deg: [0, 0, 20], size: [6, 4, 5],
     upper_floor: {height_m: 3.0, overhang_m: 0.8}, eaves: {overhang_m: 0.4, thickness_m: 0.2, material: roof_tile}}
  - {kind: wall, material: brick, from: [-13, -11], to: [-5, -11], height_m: 1.2, thickness_m: 0.3}
  - {kind: pole, material: steel, xy: [12, 0], radius_m: 0.08, height_m: 4}
scatter:
  - {template: tree, count: 6, seed: 9, region: {rectangle: [-14, -11, 14, 11]}, min_spacing_m: 3.0,
     path_clearance_m: 1.0, object_clearance_m: 1.0, material: bark, canopy_material: foliage,
     trunk_radius_m: [0.15, 0.3], trunk_height_m: [2.5, 3.5], canopy_radius_m: [1.2, 2.0], canopy_spheres: 2}
