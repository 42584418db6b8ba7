# expect-key: include
name: include_missing
include: no_such_world.yaml
