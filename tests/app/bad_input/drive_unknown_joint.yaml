# Bad: drive names joint 'crankshaft', which the URDF does not have.
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
  drives:
    crank:
      joint: crankshaft
      speed: 180 rpm
