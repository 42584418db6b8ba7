# expect-key: objects[0].canopy_material
name: unknown_material
materials:
  - {name: bark, texture: bark}
objects:
  - {kind: tree, material: bark, canopy_material: leafy_green, xy: [0, 0]}
