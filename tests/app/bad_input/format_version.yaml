# Bad: scene format version 2 is not supported.
tilth: 2
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
