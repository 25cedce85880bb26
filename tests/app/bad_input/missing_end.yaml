# Bad: time.end (required) is missing.
time:
  mbd_dt: 1 ms
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
