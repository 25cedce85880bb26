# Bad: a drive whose name is a list ([crank]), not a plain name.
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
  drives:
    [crank]: {speed: 180 rpm}
