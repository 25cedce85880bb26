# Bad: time.end given twice (yaml-cpp would silently keep the first).
time:
  end: 1 s
  mbd_dt: 1 ms
  end: 2 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
