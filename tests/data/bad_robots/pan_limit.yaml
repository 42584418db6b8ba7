# A pan limit of 1e5 degrees.
name: bad
pan_tilt:
  pan_min_deg: -170
  pan_max_deg: 100000
