# M1 tossing-type straw decomposition machine: one crank-rocker shovel unit, no soil.
# The unit on its frame is pulled at the field speed with the crank at its working speed,
# under gravity. SPEC.md M1: 0.83 m/s, PTO 540 r/min through 3:1, so the crank turns at
# 180 r/min. Outputs: log.csv (joint angles and speeds, crank torque, draft, loop gap).
tilth: 1
name: m1_fourbar

params:
  crank_speed: 180 rpm        # SPEC M1: 540 r/min PTO / 3
  forward_speed: 0.83 m/s     # SPEC M1: about 3 km/h
  hitch_height: 0.6 m         # assumption: crank centre A 0.6 m above ground (no soil here)

time:
  end: 10 s
  mbd_dt: 1 ms
  solver_iterations: 50
  loop_erp: 0.8               # loop C held within 0.04 mm at 1 kHz (0.16 mm with the default 0.2)

machine:
  urdf: ../models/m1_tossing/m1_unit.urdf
  position: [0, 0, $hitch_height]
  drives:
    crank:
      joint: crank
      speed: $crank_speed
      max_torque: 2000 N*m    # assumption: far above the unit's need, so speed is held
  loops:
    C:                        # hinge C: coupler and rocker pinned together
      link_a: coupler
      point_a: [0.314 m, 0, 0]
      link_b: rocker
      point_b: [0.314 m, 0, 0]
  hitch:
    speed: $forward_speed
    vertical: held

output:
  log_every: 5 ms
  frames:
    every: 0.5 s
    width: 1280
    height: 720
    camera: iso
