# Bad: machine.hitch is a string where a mapping is wanted.
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
  hitch: fast
