# expect-key: include
name: include_self
include: include_self.yaml
