# tiny_world.yaml with one person walking back and forth across the line y = 0 at x = 9, between the runner
# tests' start (6, 0) and the wall at x = 12 (tests/sim/scenario/scenario_people_test.cc).
name: people_world
include: tiny_world.yaml
people:
  - {name: crosser, waypoints: [[9, -3], [9, 3]], speed_mps: 1.0, material: concrete}
