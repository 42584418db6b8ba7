# expect-key: scatter[0].count
name: crowded_scatter
scatter:
  - {template: tree, count: 100, region: {rectangle: [0, 0, 10, 10]}, min_spacing_m: 4, material: default,
     canopy_material: default}
