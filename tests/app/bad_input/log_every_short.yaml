# Bad: output.log_every (0.1 ms) shorter than time.mbd_dt (1 ms).
time:
  end: 1 s
  mbd_dt: 1 ms
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
output:
  log_every: 0.1 ms
