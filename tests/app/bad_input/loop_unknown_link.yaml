# Bad: loop names link 'rocker_arm', which the URDF does not have.
time:
  end: 1 s
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
  loops:
    C:
      link_a: coupler
      point_a: [0.314 m, 0, 0]
      link_b: rocker_arm
      point_b: [0.314 m, 0, 0]
