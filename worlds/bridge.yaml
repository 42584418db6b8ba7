# bridge: a deck on pillars over a straight road; the road continues under the deck, so cells under it hold
# two drivable surfaces (road and deck top) in a multi-level map.
name: bridge
seed: 3
materials:
  - {name: grass, color: [0.36, 0.5, 0.28], texture: grass, texture_scale_m: 2.0, roughness: 0.95}
  - {name: asphalt, color: [0.25, 0.25, 0.26], texture: asphalt, texture_scale_m: 2.0}
  - {name: concrete, color: [0.62, 0.62, 0.6], texture: concrete, texture_scale_m: 2.0}
terrain:
  material: grass
  flat: {size: [60, 40], cell_m: 1.0}
paths:
  - {name: road, material: asphalt, width_m: 3.0, points: [[-25, 0], [25, 0]]}
objects:
  # Deck 12 m long across the road (world y), 4 m wide along it, 3.5 m clear above the road.
  - {kind: bridge, name: bridge, material: concrete, xy: [0, 0], rpy_deg: [0, 0, 90], length_m: 12, width_m: 4,
     deck_thickness_m: 0.5, clearance_m: 3.5, pillar_radius_m: 0.35, pillars_per_side: 2, railing_height_m: 1.0}
