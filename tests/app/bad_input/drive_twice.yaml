# Bad: two drives on the same joint 'crank'.
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
  drives:
    crank:
      speed: 180 rpm
    crank_again:
      joint: crank
      speed: 90 rpm
