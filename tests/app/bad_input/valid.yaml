# Valid: the base scene for the bad --set cases and the bad CLI options.
tilth: 1
params:
  crank_speed: 180 rpm
  end_time: 0.05 s
time:
  end: $end_time
  mbd_dt: 1 ms
machine:
  urdf: ../../../models/m1_tossing/m1_unit.urdf
  position: [0, 0, 0.6 m]
  drives:
    crank:
      speed: $crank_speed
  loops:
    C:
      link_a: coupler
      point_a: [0.314 m, 0, 0]
      link_b: rocker
      point_b: [0.314 m, 0, 0]
  hitch:
    speed: 0.83 m/s
