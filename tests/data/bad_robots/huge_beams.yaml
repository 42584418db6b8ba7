# 1e8 beams per scan would fill the memory.
name: bad
laser:
  fov_deg: 180
  beams: 100000000
