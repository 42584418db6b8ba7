# A camera 100000 pixels wide: refused at load, with the line, not at run time.
name: bad
camera:
  enabled: true
  width: 100000
