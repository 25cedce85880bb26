# Bad: hitch.vertical 'sideways' is not one of held, float.
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
  hitch:
    vertical: sideways
