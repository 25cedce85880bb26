# SPEC M3's rotary cutting rig: a rotary blade of 245 mm rotary radius on a shaft along y,
# driven at `speed`, cuts five 164 mm straws of the M3 bonded-tube model (4920 spheres
# each, the calibrated bond set) that lie side by side along the shaft, `depth` below it,
# each clamped at both ends (the clamps 164 mm apart, symmetric about the blade) to the
# carriage the cam moves. Rig: models/rigs/rotary_cutting.urdf (tools/meshgen,
# docs/models/rigs.md). SPEC's conditions: 280 r/min at 150 mm, 300 at 165, 320 at 180.
#   tilth run scenes/m3_rotary_cutting.yaml --set speed=280rpm --set depth=150mm
# summary.json: metrics.peak_cutting_torque_Nm (the shaft drive's torque at its largest
# magnitude, and _at_s when; it includes the blade's own weight about the shaft, about
# 0.2 N m before any contact), bed.bonds_broken.
# log.csv: the torque-time curve (shaft.torque), the clamps' pull (clamp.*.fz, N), the
# carriage's feed force (feed.force).
# Model only what the scene needs (docs/models/m3_straw.md, "Rotary cutting"):
# - the cam's approach is not simulated: the straws start where it leaves them, at rest,
#   and the blade at its steady speed (its drive holds it from t = 0), its side edge at
#   r = 165 mm 20 deg behind the lowest line under the shaft (it turns 8, 13 and 18 deg
#   before the first straw at 150, 165 and 180 mm); the carriage's drive holds it still
#   and logs what the straws push it with.
# - the run ends when the blade has turned 55 deg: its 50 mm side part past all five straws
#   at 180 mm.
# - the blade's bent (transverse) tip and the rig's frame are left out: the straws reach
#   r = 184 mm at most, the tip starts beyond 200 mm.
# With SPEC's calibrated set the straw cannot be cut (docs/models/m3_straw.md, "Rotary
# cutting"): a bond breaks only at 18 mm of stretch, a straw-steel contact carries 0.6 N
# before the blade's edge presses a sphere through its surface, and the run stops there
# (exit 3 at t = 9.49 ms, 300 r/min and 165 mm, no bond broken). The scenes check expects it:
# check_scenes: expect exit 3 (SPEC M3's bond set cannot break under a blade: a sphere is pressed through it)
tilth: 1
name: m3_rotary_cutting

params:
  speed: 300 rpm      # SPEC M3: 280, 300, 320 r/min
  depth: 165 mm       # SPEC M3: 150, 165, 180 mm, the straws' axes below the shaft
  spacing: 7.93 mm    # assumed: the straws side by side, 1 mm apart (SPEC gives none)
param_limits:
  speed: {above: 0 rpm, max: 750 rpm}   # SPEC's servo, 0-750 r/min
  depth: {min: 100 mm, max: 200 mm}     # the straws inside the side part (80 to 245 mm)

time:
  end: 55 deg / $speed
  coupling: 20               # Bullet every 20 DEM steps (mbd_dt 1e-5 s), as the bending rig

bed:
  dt: 5e-7 s                 # SPEC M3
  materials:                 # SPEC M3
    straw: {density: 241 kg/m^3, shear_modulus: 1e6 Pa, poisson: 0.4}
    steel: {density: 7865 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.3}
  pairs:                     # SPEC M3 friction; restitution 0.3 (calibrated set)
    straw-straw: {restitution: 0.3, friction: 0.146, rolling_friction: 0.104}
    straw-steel: {restitution: 0.3, friction: 0.164, rolling_friction: 0.088}
  bin:                       # a box round the straws (the blade passes through it)
    origin: [-0.06 m, -0.1 m, -$depth - 0.02 m]
    size: [0.12 m, 0.2 m, 0.04 m]
    material: steel
  tube:                      # SPEC M3's straw, five of them along y, side by side in x
    material: straw
    radius: 0.4 mm
    length: 164 mm
    outer_diameter: 6.93 mm
    wall: 0.79 mm
    rings: 205
    per_ring: 24
    axis: [0, 1, 0]
    centre: [0, 0, -$depth]
    copies: 5
    spacing: [$spacing, 0, 0]
  bonds:                     # SPEC M3 calibrated set (scenes/m3_straw_bending.yaml)
    material: straw
    normal_stiffness: 3.040e10 N/m^3
    shear_stiffness: 2.296e10 N/m^3
    radius: 0.48 mm
    normal_strength: 5.5e8 Pa
    shear_strength: 5.5e8 Pa
    max_gap: 0.1 mm
  clamps:                    # the four end rings of every straw (3.2 mm), on the carriage
    left:
      region: {lo: [-0.03 m, -0.083 m, -$depth - 6 mm], hi: [0.03 m, -0.0788 m, -$depth + 6 mm]}
      link: carriage
    right:
      region: {lo: [-0.03 m, 0.0788 m, -$depth - 6 mm], hi: [0.03 m, 0.083 m, -$depth + 6 mm]}
      link: carriage

machine:
  urdf: ../models/rigs/rotary_cutting.urdf
  position: [0, 0, 0]
  drives:
    shaft: {speed: $speed, max_torque: 1000 N*m}
    feed: {speed: 0 m/s, max_force: 10000 N}
  contacts:
    blade: {material: steel}
  hitch: {speed: 0 m/s, vertical: held}

metrics:
  peaks:
    peak_cutting_torque_Nm: {signal: shaft.torque}

output:
  log_every: 0.02 ms
  frames:                    # the blade's plane seen from -y, the straws cut away to 5 mm
    every: 2.5 ms            # either side of it, coloured by intact bonds
    camera: side
    color: bond
    slab: {normal: [0, 1, 0], from: -5 mm, to: 5 mm}
  # A cut has no steady part: its result is the peak torque.
  steady: {signals: []}
  # The bin is a box round the straws, not a soil bin (as the bending rig's).
  wall_margin: 0 m
