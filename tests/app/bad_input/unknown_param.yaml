# Bad: reference to an undeclared parameter $nope.
params:
  depth: 100 mm
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
  position: [0, 0, 0.5 m + $nope]
