# expect-key: terrain
name: include_with_terrain
include: ../../../worlds/flat_box.yaml
terrain: {flat: {size: [5, 5]}}
