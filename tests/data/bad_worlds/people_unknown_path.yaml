# expect-key: people[0].path
# A route naming a path the world does not have.
name: bad
materials:
  - {name: clothes}
people:
  - {name: walker, path: corridor, material: clothes}
