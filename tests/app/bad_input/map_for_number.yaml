# Bad: time.end is a mapping where a number is wanted.
time:
  end:
    value: 1
    unit: s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
