# The tilt range is reversed.
name: bad
pan_tilt:
  tilt_min_deg: 30
  tilt_max_deg: -30
