# expect-key: people[0].speed_mps
# A walking person faster than a sprinter (the range is [-3, 3] m/s).
name: bad
materials:
  - {name: clothes}
people:
  - {name: runner, waypoints: [[0, 0], [10, 0]], speed_mps: 12, material: clothes}
