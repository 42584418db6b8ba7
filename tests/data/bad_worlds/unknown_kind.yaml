# expect-key: objects[0].kind
name: unknown_kind
objects:
  - {kind: fountain, material: default, xy: [0, 0]}
