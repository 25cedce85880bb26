# Bad: YAML syntax error, a flow sequence that is never closed (line 5).
time:
  end: 1 s
machine:
  position: [0, 0, 0.6 m
  urdf: ../../../models/m1_tossing/m1_unit.urdf
