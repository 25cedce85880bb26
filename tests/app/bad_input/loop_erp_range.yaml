# Bad: time.loop_erp 2 is out of its range 0..1.
time:
  end: 1 s
  loop_erp: 2
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
