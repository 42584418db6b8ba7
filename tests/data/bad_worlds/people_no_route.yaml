# expect-key: people[0]
# A person without a route (neither `path` nor `waypoints`).
name: bad
materials:
  - {name: clothes}
people:
  - {name: walker, material: clothes}
