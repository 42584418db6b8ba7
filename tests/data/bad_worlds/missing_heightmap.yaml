# expect-key: terrain.heightmap.file
name: missing_heightmap
terrain:
  heightmap: {file: no_such_heightmap.png, cell_m: 0.5, z_min_m: 0, z_max_m: 5}
