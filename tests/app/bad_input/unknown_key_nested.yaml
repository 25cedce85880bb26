# Bad: unknown key 'dt' under time: (the key is mbd_dt).
time:
  end: 1 s
  dt: 1 ms
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
