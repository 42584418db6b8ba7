# A misspelt key must be an error, not silently ignored.
name: bad
laser:
  beams: 181
  fov_degrees: 180
