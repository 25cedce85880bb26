# Bad: unit exponent too large for an integer (s^99999999999) in time.end.
time:
  end: 1 s^99999999999
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
