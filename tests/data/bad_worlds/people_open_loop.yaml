# expect-key: people[0].mode
# `loop` on an open route: it has no way back to its start.
name: bad
materials:
  - {name: clothes}
paths:
  - {name: lane, points: [[0, 0], [5, 0]]}
people:
  - {name: walker, path: lane, mode: loop, material: clothes}
