# expect-key: people[0].waypoints
# A route point outside the terrain (the default flat terrain spans [-50, 50] m): people walk on the ground.
name: bad
materials:
  - {name: clothes}
people:
  - {name: lost, waypoints: [[0, 0], [400, 0]], material: clothes}
