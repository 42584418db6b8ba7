# A world whose box names a material that is not defined: the scenario that uses it must fail with this file.
name: unknown_material
materials:
  - {name: concrete}
terrain:
  flat: {size: [20, 20]}
objects:
  - {kind: box, xyz: [3, 0, 0], size: [1, 1, 1],
     material: unobtainium}
