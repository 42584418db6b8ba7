name: unknown_path
world: ../scenarios/tiny_world.yaml
duration_s: 5
controller:
  waypoints:
    path: highway_to_nowhere
