# expect-key: objects[0].trunk_height_m
# A trunk 1e300 m high.
name: bad
materials:
  - {name: bark}
  - {name: leaves}
objects:
  - {kind: tree, xy: [3, 0], material: bark, canopy_material: leaves, trunk_height_m: 1e300}
