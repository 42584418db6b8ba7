# A word where a number belongs.
name: bad
wheels:
  radius_m: 0.11
  track_m: wide
