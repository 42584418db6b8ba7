# A world with a box 5 km long on a 20 m terrain.
name: huge_object
materials:
  - {name: concrete}
terrain:
  flat: {size: [20, 20]}
objects:
  - {kind: box, xyz: [3, 0, 0], material: concrete,
     size: [5000, 1, 1]}
