# Bad: the URDF uses a floating joint (unsupported type).
time:
  end: 1 s
machine:
  urdf: floating.urdf
