# expect-key: materials[0].texture
name: unknown_texture
materials:
  - {name: odd, texture: plaid}
