# Bad: loop points far apart at the start (coupler end C vs the rocker's pivot D).
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
  loops:
    C:
      link_a: coupler
      point_a: [0.314 m, 0, 0]
      link_b: rocker
      point_b: [0, 0, 0]
