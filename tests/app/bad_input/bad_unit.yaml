# Bad: unknown unit 'furlongs' in time.end.
time:
  end: 12 furlongs
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
