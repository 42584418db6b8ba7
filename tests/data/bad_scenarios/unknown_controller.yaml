name: unknown_controller
world: ../scenarios/tiny_world.yaml
duration_s: 5
controller:
  teleport: {to: [10, 10]}
