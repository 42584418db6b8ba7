# expect-key: terrain.flat.heigth_m
name: unknown_key
terrain:
  flat: {size: [10, 10], heigth_m: 1.0}
