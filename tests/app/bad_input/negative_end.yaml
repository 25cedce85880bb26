# Bad: negative time.end.
time:
  end: -1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
