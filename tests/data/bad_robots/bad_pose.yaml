# A mount with two numbers instead of three.
name: bad
pan_tilt:
  mount: {xyz: [0.1, 0.2]}
