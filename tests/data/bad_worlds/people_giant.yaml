# expect-key: people[0].height_m
# A person 1e5 m tall passes the generic length range but not a person's [0.5, 2.5] m.
name: bad
materials:
  - {name: clothes}
people:
  - {name: giant, waypoints: [[0, 0], [5, 0]], height_m: 1e5, material: clothes}
