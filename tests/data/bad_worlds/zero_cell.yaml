# expect-key: terrain.procedural.cell_m
name: zero_cell
terrain:
  procedural: {size: [50, 50], cell_m: 0, octaves: [{wavelength_m: 10, amplitude_m: 1}]}
