# campus: about 195 x 146 m of rolling procedural terrain (slopes up to ~15 deg, flattened along the paths),
# 24 buildings (some with eaves or an overhanging upper floor), an avenue of trees whose canopies overhang
# main_loop plus scattered trees, lamp poles, garden walls and a footbridge whose underpass is on the route.
# main_loop is a closed 283.9 m loop, >= 1 m clear of trunks, pillars, walls and buildings for a 0.5 m robot.
name: campus
seed: 2026
lighting: {sun_direction: [-0.45, -0.3, -0.84], sun_color: [1.0, 0.96, 0.88], ambient: [0.33, 0.35, 0.4]}
materials:
  - {name: grass, color: [0.34, 0.48, 0.25], texture: grass, texture_scale_m: 2.0, texture_seed: 0, roughness: 0.95}
  - {name: asphalt, color: [0.24, 0.24, 0.25], texture: asphalt, texture_scale_m: 2.0, texture_seed: 0, roughness: 0.90}
  - {name: concrete, color: [0.62, 0.62, 0.60], texture: concrete, texture_scale_m: 2.0, texture_seed: 0, roughness: 0.85}
  - {name: brick, color: [0.58, 0.30, 0.22], texture: brick, texture_scale_m: 1.5, texture_seed: 0, roughness: 0.90}
  - {name: plaster, color: [0.85, 0.82, 0.74], texture: painted_wall, texture_scale_m: 2.0, texture_seed: 0, roughness: 0.80}
  - {name: roof_tile, color: [0.50, 0.25, 0.20], texture: tile, texture_scale_m: 1.0, texture_seed: 0, roughness: 0.80}
  - {name: bark, color: [0.36, 0.27, 0.20], texture: bark, texture_scale_m: 0.5, texture_seed: 0, roughness: 0.95}
  - {name: foliage, color: [0.20, 0.42, 0.18], texture: foliage, texture_scale_m: 1.0, texture_seed: 0, roughness: 1.00}
  - {name: foliage_dark, color: [0.14, 0.32, 0.14], texture: foliage, texture_scale_m: 1.2, texture_seed: 7, roughness: 1.00}
  - {name: steel, color: [0.55, 0.57, 0.60], texture: metal, texture_scale_m: 1.0, texture_seed: 0, roughness: 0.35}
paths:
  - name: main_loop
    material: asphalt
    width_m: 3.0
    closed: true
    points: [[-41.5, -27.0], [41.5, -27.0], [47.5, -21.0], [47.5, 21.0], [41.5, 27.0], [-41.5, 27.0], [-47.5, 21.0], [-47.5, -21.0]]
  - {name: west_lane, material: asphalt, width_m: 2.5, points: [[-47.5, 0.0], [-88.0, 0.0]]}
terrain:
  material: grass
  procedural:
    size: [195, 146]
    cell_m: 0.5
    seed: 77
    octaves: [{wavelength_m: 70, amplitude_m: 6.0}, {wavelength_m: 28, amplitude_m: 2.0}, {wavelength_m: 9, amplitude_m: 0.25}]
    max_slope_deg: 15
    flatten_paths: {margin_m: 1.0, blend_m: 12, smooth_m: 16, max_slope_deg: 6}
objects:
  - {kind: building, name: building_01, material: brick, xy: [-32.0, 12.0], rpy_deg: [0, 0, 0], size: [14, 10, 6], eaves: {overhang_m: 0.8, thickness_m: 0.25, material: roof_tile}}
  - {kind: building, name: building_02, material: plaster, xy: [-32.0, -12.0], rpy_deg: [0, 0, 0], size: [12, 12, 8], upper_floor: {height_m: 3.0, overhang_m: 1.5}, eaves: {overhang_m: 0.4, thickness_m: 0.2, material: roof_tile}}
  - {kind: building, name: building_03, material: concrete, xy: [-12.0, 14.0], rpy_deg: [0, 0, 0], size: [16, 8, 5], eaves: {overhang_m: 0.8, thickness_m: 0.25, material: roof_tile}}
  - {kind: building, name: building_04, material: brick, xy: [-12.0, -13.0], rpy_deg: [0, 0, 0], size: [10, 14, 9]}
  - {kind: building, name: building_05, material: plaster, xy: [10.0, 13.0], rpy_deg: [0, 0, 0], size: [12, 9, 7], eaves: {overhang_m: 0.8, thickness_m: 0.25, material: roof_tile}}
  - {kind: building, name: building_06, material: concrete, xy: [10.0, -12.0], rpy_deg: [0, 0, 0], size: [14, 10, 4], upper_floor: {height_m: 3.0, overhang_m: 1.5}, eaves: {overhang_m: 0.4, thickness_m: 0.2, material: roof_tile}}
  - {kind: building, name: building_07, material: concrete, xy: [31.0, 12.0], rpy_deg: [0, 0, 0], size: [10, 10, 10]}
  - {kind: building, name: building_08, material: brick, xy: [31.0, -13.0], rpy_deg: [0, 0, 0], size: [12, 8, 6], eaves: {overhang_m: 0.8, thickness_m: 0.25, material: roof_tile}}
  - {kind: building, name: building_09, material: plaster, xy: [0.0, 0.0], rpy_deg: [0, 0, 30], size: [8, 6, 3.5], eaves: {overhang_m: 0.8, thickness_m: 0.25, material: roof_tile}}
  - {kind: building, name: building_10, material: concrete, xy: [-70.0, -50.0], rpy_deg: [0, 0, 0], size: [16, 12, 8]}
  - {kind: building, name: building_11, material: brick, xy: [-45.0, -48.0], rpy_deg: [0, 0, 10], size: [12, 10, 6], eaves: {overhang_m: 0.8, thickness_m: 0.25, material: roof_tile}}
  - {kind: building, name: building_12, material: concrete, xy: [-20.0, -52.0], rpy_deg: [0, 0, 0], size: [14, 14, 12], upper_floor: {height_m: 3.0, overhang_m: 1.5}, eaves: {overhang_m: 0.4, thickness_m: 0.2, material: roof_tile}}
  - {kind: building, name: building_13, material: plaster, xy: [5.0, -48.0], rpy_deg: [0, 0, -15], size: [10, 8, 5]}
  - {kind: building, name: building_14, material: brick, xy: [30.0, -50.0], rpy_deg: [0, 0, 0], size: [18, 10, 7], eaves: {overhang_m: 0.8, thickness_m: 0.25, material: roof_tile}}
  - {kind: building, name: building_15, material: concrete, xy: [65.0, -50.0], rpy_deg: [0, 0, 0], size: [12, 16, 9]}
  - {kind: building, name: building_16, material: brick, xy: [-65.0, 50.0], rpy_deg: [0, 0, 0], size: [14, 10, 7], eaves: {overhang_m: 0.8, thickness_m: 0.25, material: roof_tile}}
  - {kind: building, name: building_17, material: plaster, xy: [-38.0, 52.0], rpy_deg: [0, 0, 20], size: [10, 12, 5]}
  - {kind: building, name: building_18, material: concrete, xy: [-12.0, 50.0], rpy_deg: [0, 0, 0], size: [12, 8, 6], upper_floor: {height_m: 3.0, overhang_m: 1.5}, eaves: {overhang_m: 0.4, thickness_m: 0.2, material: roof_tile}}
  - {kind: building, name: building_19, material: brick, xy: [20.0, 50.0], rpy_deg: [0, 0, 0], size: [16, 10, 8], eaves: {overhang_m: 0.8, thickness_m: 0.25, material: roof_tile}}
  - {kind: building, name: building_20, material: concrete, xy: [50.0, 48.0], rpy_deg: [0, 0, 0], size: [10, 10, 11]}
  - {kind: building, name: building_21, material: plaster, xy: [72.0, 0.0], rpy_deg: [0, 0, 0], size: [14, 20, 6], eaves: {overhang_m: 0.8, thickness_m: 0.25, material: roof_tile}}
  - {kind: building, name: building_22, material: brick, xy: [75.0, 30.0], rpy_deg: [0, 0, 0], size: [10, 10, 4]}
  - {kind: building, name: building_23, material: concrete, xy: [-75.0, 22.0], rpy_deg: [0, 0, 0], size: [12, 18, 7], upper_floor: {height_m: 3.0, overhang_m: 1.5}, eaves: {overhang_m: 0.4, thickness_m: 0.2, material: roof_tile}}
  - {kind: building, name: building_24, material: brick, xy: [-78.0, -25.0], rpy_deg: [0, 0, 0], size: [10, 10, 5], eaves: {overhang_m: 0.8, thickness_m: 0.25, material: roof_tile}}
  - {kind: bridge, name: footbridge, material: concrete, pillar_material: concrete, xy: [0.0, 27.0], rpy_deg: [0, 0, 90],
     length_m: 14, width_m: 4, deck_thickness_m: 0.5, clearance_m: 3.5, pillar_radius_m: 0.35, pillars_per_side: 2,
     railing_height_m: 1.0}
  - {kind: wall, name: garden_wall_south, material: brick, from: [-30, -33.5], to: [-5, -33.5], height_m: 1.2, thickness_m: 0.3}
  - {kind: wall, name: garden_wall_west, material: brick, from: [-55, -18], to: [-55, 14], height_m: 2.0, thickness_m: 0.3,
     doors: [{at_m: 18.0, width_m: 3.0}]}
  - {kind: wall, name: yard_wall_east, material: concrete, from: [54, -20], to: [54, -5], height_m: 1.8, thickness_m: 0.25}
  - {kind: tree, name: avenue_01, material: bark, canopy_material: foliage, xy: [-37.50, -30.40], rpy_deg: [0, 0, 47], trunk_radius_m: 0.22, trunk_height_m: 2.98, canopy_radius_m: 3.96, canopy_spheres: 2}
  - {kind: tree, name: avenue_02, material: bark, canopy_material: foliage, xy: [-26.50, -23.80], rpy_deg: [0, 0, 94], trunk_radius_m: 0.22, trunk_height_m: 3.16, canopy_radius_m: 3.72, canopy_spheres: 3}
  - {kind: tree, name: avenue_03, material: bark, canopy_material: foliage_dark, xy: [-15.50, -30.40], rpy_deg: [0, 0, 141], trunk_radius_m: 0.22, trunk_height_m: 3.34, canopy_radius_m: 3.48, canopy_spheres: 1}
  - {kind: tree, name: avenue_04, material: bark, canopy_material: foliage, xy: [-4.50, -23.80], rpy_deg: [0, 0, 188], trunk_radius_m: 0.22, trunk_height_m: 2.92, canopy_radius_m: 4.04, canopy_spheres: 2}
  - {kind: tree, name: avenue_05, material: bark, canopy_material: foliage, xy: [6.50, -30.40], rpy_deg: [0, 0, 235], trunk_radius_m: 0.22, trunk_height_m: 3.10, canopy_radius_m: 3.80, canopy_spheres: 3}
  - {kind: tree, name: avenue_06, material: bark, canopy_material: foliage_dark, xy: [17.50, -23.80], rpy_deg: [0, 0, 282], trunk_radius_m: 0.22, trunk_height_m: 3.28, canopy_radius_m: 3.56, canopy_spheres: 1}
  - {kind: tree, name: avenue_07, material: bark, canopy_material: foliage, xy: [28.50, -30.40], rpy_deg: [0, 0, 329], trunk_radius_m: 0.22, trunk_height_m: 2.86, canopy_radius_m: 4.12, canopy_spheres: 2}
  - {kind: tree, name: avenue_08, material: bark, canopy_material: foliage, xy: [44.30, -9.49], rpy_deg: [0, 0, 16], trunk_radius_m: 0.22, trunk_height_m: 3.04, canopy_radius_m: 3.88, canopy_spheres: 3}
  - {kind: tree, name: avenue_09, material: bark, canopy_material: foliage_dark, xy: [50.90, 1.51], rpy_deg: [0, 0, 63], trunk_radius_m: 0.22, trunk_height_m: 3.22, canopy_radius_m: 3.64, canopy_spheres: 1}
  - {kind: tree, name: avenue_10, material: bark, canopy_material: foliage, xy: [44.30, 12.51], rpy_deg: [0, 0, 110], trunk_radius_m: 0.22, trunk_height_m: 2.80, canopy_radius_m: 3.40, canopy_spheres: 2}
  - {kind: tree, name: avenue_11, material: bark, canopy_material: foliage, xy: [36.47, 23.80], rpy_deg: [0, 0, 157], trunk_radius_m: 0.22, trunk_height_m: 2.98, canopy_radius_m: 3.96, canopy_spheres: 3}
  - {kind: tree, name: avenue_12, material: bark, canopy_material: foliage_dark, xy: [25.47, 30.40], rpy_deg: [0, 0, 204], trunk_radius_m: 0.22, trunk_height_m: 3.16, canopy_radius_m: 3.72, canopy_spheres: 1}
  - {kind: tree, name: avenue_13, material: bark, canopy_material: foliage, xy: [14.47, 23.80], rpy_deg: [0, 0, 251], trunk_radius_m: 0.22, trunk_height_m: 3.34, canopy_radius_m: 3.48, canopy_spheres: 2}
  - {kind: tree, name: avenue_14, material: bark, canopy_material: foliage, xy: [-18.53, 30.40], rpy_deg: [0, 0, 298], trunk_radius_m: 0.22, trunk_height_m: 2.92, canopy_radius_m: 4.04, canopy_spheres: 3}
  - {kind: tree, name: avenue_15, material: bark, canopy_material: foliage_dark, xy: [-29.53, 23.80], rpy_deg: [0, 0, 345], trunk_radius_m: 0.22, trunk_height_m: 3.10, canopy_radius_m: 3.80, canopy_spheres: 1}
  - {kind: tree, name: avenue_16, material: bark, canopy_material: foliage, xy: [-50.90, 8.46], rpy_deg: [0, 0, 32], trunk_radius_m: 0.22, trunk_height_m: 3.28, canopy_radius_m: 3.56, canopy_spheres: 2}
  - {kind: tree, name: avenue_17, material: bark, canopy_material: foliage, xy: [-44.30, -2.54], rpy_deg: [0, 0, 79], trunk_radius_m: 0.22, trunk_height_m: 2.86, canopy_radius_m: 4.12, canopy_spheres: 3}
  - {kind: tree, name: avenue_18, material: bark, canopy_material: foliage_dark, xy: [-50.90, -13.54], rpy_deg: [0, 0, 126], trunk_radius_m: 0.22, trunk_height_m: 3.04, canopy_radius_m: 3.88, canopy_spheres: 1}
  - {kind: tree, name: avenue_19, material: bark, canopy_material: foliage, xy: [-42.73, -21.24], rpy_deg: [0, 0, 173], trunk_radius_m: 0.22, trunk_height_m: 3.22, canopy_radius_m: 3.64, canopy_spheres: 2}
  - {kind: pole, name: lamp_01, material: steel, xy: [-32.00, -29.90], radius_m: 0.08, height_m: 4.5, head_radius_m: 0.25}
  - {kind: pole, name: lamp_02, material: steel, xy: [1.00, -29.90], radius_m: 0.08, height_m: 4.5, head_radius_m: 0.25}
  - {kind: pole, name: lamp_03, material: steel, xy: [34.00, -29.90], radius_m: 0.08, height_m: 4.5, head_radius_m: 0.25}
  - {kind: pole, name: lamp_04, material: steel, xy: [50.40, -3.99], radius_m: 0.08, height_m: 4.5, head_radius_m: 0.25}
  - {kind: pole, name: lamp_05, material: steel, xy: [8.97, 29.90], radius_m: 0.08, height_m: 4.5, head_radius_m: 0.25}
  - {kind: pole, name: lamp_06, material: steel, xy: [-24.03, 29.90], radius_m: 0.08, height_m: 4.5, head_radius_m: 0.25}
  - {kind: pole, name: lamp_07, material: steel, xy: [-50.40, 13.96], radius_m: 0.08, height_m: 4.5, head_radius_m: 0.25}
  - {kind: pole, name: lamp_08, material: steel, xy: [-50.40, -19.04], radius_m: 0.08, height_m: 4.5, head_radius_m: 0.25}
scatter:
  - {template: tree, count: 90, seed: 2026, region: {rectangle: [-94, -70, 94, 70]}, min_spacing_m: 5.0,
     path_clearance_m: 1.5, object_clearance_m: 3.0, material: bark, canopy_material: foliage,
     trunk_radius_m: [0.15, 0.35], trunk_height_m: [2.6, 3.6], canopy_radius_m: [1.8, 3.4], canopy_spheres: 2}
  - {template: pole, count: 12, seed: 7, region: {polygon: [[-94, -70], [94, -70], [94, -32], [-94, -32]]}, min_spacing_m: 8.0,
     path_clearance_m: 2.0, object_clearance_m: 2.0, material: steel, radius_m: [0.06, 0.1], height_m: [3, 5]}
