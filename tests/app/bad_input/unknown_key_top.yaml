# Bad: unknown top-level key 'solver' (line 6).
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
solver: fast
