# expect-key: people[0].velocity
# An unknown key in a person (the speed is speed_mps).
name: bad
materials:
  - {name: clothes}
people:
  - {name: walker, waypoints: [[0, 0], [5, 0]], velocity: 1.0, material: clothes}
