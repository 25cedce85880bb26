# Bad: drive speed in m/s on the revolute (continuous) joint 'crank'.
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
  drives:
    crank:
      speed: 1 m/s
