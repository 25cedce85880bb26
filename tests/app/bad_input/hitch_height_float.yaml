# Bad: hitch both held at a height and floating (height with vertical: float).
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
  hitch:
    speed: 0.83 m/s
    vertical: float
    down_force: 500 N
    height: 0.6 m
