# A distortion coefficient of 50.
name: bad
camera:
  enabled: true
  distortion: [50, 0, 0, 0, 0]
