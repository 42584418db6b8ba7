# 20 km of flat ground: fine to simulate, too large for a 2 cm map.
name: wide_world
terrain:
  flat: {size: [20000, 20000], cell_m: 100}
