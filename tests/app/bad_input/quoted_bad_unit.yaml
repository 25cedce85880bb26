# Bad: unknown unit 'furlongs' in a quoted time.end (column must count the quote).
time:
  end: "12 furlongs"
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
