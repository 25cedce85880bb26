# Bad: hitch speed given as a length (100 mm), not a speed.
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
  hitch:
    speed: 100 mm
