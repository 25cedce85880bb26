# SPEC M3 three-point bending of a rice straw: a hollow tube of 4920 bonded spheres
# (164 mm long, 6.93 mm outer diameter, 0.79 mm wall) on two supports 60 mm apart, loaded
# in the middle by a nose moving down at 300 mm/min, with the calibrated bond set.
# summary.json: signals."nose.soil_fz".max is the peak force on the nose (max_at_s when);
# log.csv is the force-displacement curve (nose.angle: the nose's travel in m; nose.soil_fz).
# Measured mean peak 2.75 N (30 samples); the original study's code gave 2.80 N. tilth at
# the SPEC rate (the reference: 6.4e6 steps, 2.5 h on one core): 3.00 N (2.986 N as a
# 0.5 mm running mean); at 10x 3.03 N, 30x 3.05 N, 100x 3.17 N (docs/bonds.md, "The M3
# bending test"). For studies run the nose at 30x (9000 mm/min, ~9 min on one core): its
# peak is 1.7 % above the reference (0.6 % smoothed); 100x is 5.6 % above. Density scaling
# (bed.density_scale s, gravity on the bed / s) at the SPEC rate is the unscaled straw at
# sqrt(s) x the rate, step for step: s = 900 with dt 1.5e-5 s gives the 30x figures at the
# same cost, keeping the real rate and clock (s = 1e4: the 100x ones, 5.6 % off).
#   tilth check scenes/m3_straw_bending.yaml                      (cost of the full-rate run)
#   tilth run scenes/m3_straw_bending.yaml --set nose_speed=9000mm/min --threads 1   (30x)
#   tilth run scenes/m3_straw_bending.yaml --set bed.density_scale=900 --set bed.dt=1.5e-5s
#     --threads 1                                                 (the same, at the real rate)
tilth: 1
name: m3_straw_bending

params:
  nose_speed: 300 mm/min     # SPEC M3 loading rate
  travel: 16 mm              # nose travel simulated: the force plateaus from ~9 mm
  # Straw centre height: its lowest spheres' surface (mid-wall radius 3.07 mm + r 0.4 mm)
  # 5 um above the supports' tops (z = 0); the nose starts 7 mm above them (the rig).
  straw_z: 3.475 mm

time:
  end: $travel / $nose_speed
  coupling: 20               # Bullet every 20 DEM steps (mbd_dt 1e-5 s)

bed:
  dt: 5e-7 s                 # SPEC M3
  materials:                 # SPEC M3
    straw: {density: 241 kg/m^3, shear_modulus: 1e6 Pa, poisson: 0.4}
    steel: {density: 7865 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.3}
  pairs:                     # SPEC M3 friction; restitution 0.3 (calibrated set)
    straw-straw: {restitution: 0.3, friction: 0.146, rolling_friction: 0.104}
    straw-steel: {restitution: 0.3, friction: 0.164, rolling_friction: 0.088}
  bin:                       # a box around the rig (the straw never reaches its walls)
    origin: [-0.1 m, -0.02 m, -0.03 m]
    size: [0.2 m, 0.04 m, 0.05 m]
    material: steel
  tube:                      # SPEC M3: 205 rings x 24 spheres = 4920
    material: straw
    radius: 0.4 mm
    length: 164 mm
    outer_diameter: 6.93 mm
    wall: 0.79 mm
    rings: 205
    per_ring: 24
    axis: [1, 0, 0]
    centre: [0, 0, $straw_z]
  bonds:                     # SPEC M3 calibrated set; neighbours along (gap 0) and around
    material: straw          # (gap 1.5 um) are bonded, diagonals (gap 0.33 mm) are not
    normal_stiffness: 3.040e10 N/m^3
    shear_stiffness: 2.296e10 N/m^3
    radius: 0.48 mm
    normal_strength: 5.5e8 Pa
    shear_strength: 5.5e8 Pa
    max_gap: 0.1 mm

machine:
  urdf: ../models/rigs/three_point_bending.urdf
  position: [0, 0, 0]
  drives:
    nose: {speed: $nose_speed, max_force: 1000 N}
  contacts:
    support_left: {material: steel}
    support_right: {material: steel}
    nose: {material: steel}
  hitch: {speed: 0 m/s, vertical: held}

output:
  log_every: 5 um / $nose_speed   # a row every 5 um of nose travel
  # A bending test has no steady part: its result is the peak (signals."nose.soil_fz".max),
  # so no signal's steadiness is warned about.
  steady: {signals: []}
  # The bin is a box around the rig, 10 mm from the supports' and the nose's ends: no
  # particle is pushed against its walls, so the soil-bin wall check (a working depth, here
  # the 17 mm the links reach below the straw's top) only warns of the box itself.
  wall_margin: 0 m
