# SPEC M2's rotor strip (models/m2_rotor/m2_strip.urdf: one seedbed band with its shovel and
# the stubble band beside it, 250 mm) in a bed that repeats across (bin.walls: periodic_y),
# of dry, unbonded soil spheres of 8 mm radius: a check of the machine and the periodic bed,
# not SPEC's bed. SPEC's soil is bonded 4 mm spheres (docs/bonds.md: with SPEC's bond set
# read literally the contact cannot cut it); no straw, no fertiliser, no metrics yet
# (issue 14). Rotor 345 r/min up-cut, 2.5 km/h, tillage depth 150 mm (the rotor axis
# 95 mm above the surface).
#   tilth run scenes/m2_strip_unbonded.yaml
tilth: 1
name: m2_strip_unbonded

params:
  rotor_speed: 345 rpm        # SPEC M2
  forward_speed: 2.5 km/h     # SPEC M2
  depth: 150 mm               # SPEC M2 tillage depth (the deep blades' 245 mm tips)

param_limits:
  # The blades are made for SPEC's 150 mm (tools/meshgen/m2_blades.yaml); deeper than 170 mm
  # (the 245 mm deep blades less the 75 mm tube's radius) the tube itself is in the soil.
  depth: {above: 0 mm, max: 170 mm}
  rotor_speed: {above: 0 rpm}
  forward_speed: {above: 0 km/h}

time:
  end: 2.4 s                  # the rotor's axis 1.35 m into the 2.4 m bed
  coupling: 10

bed:
  # The blades' tips sweep 14 m/s (310 mm at 345 r/min plus travel): 1.6e-5 s keeps the
  # sweep near 0.03 of a radius per step (docs/trade-off.md; tilth warns above it).
  dt: 1.6e-5 s
  prepare_dt: 1e-4 s
  materials:                  # SPEC M2
    soil: {density: 2315 kg/m^3, shear_modulus: 1.82e6 Pa, poisson: 0.37}
    steel: {density: 7850 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}    # M1's (assumed)
    soil-steel: {restitution: 0.422, friction: 0.482, rolling_friction: 0.222} # SPEC M2
  bin:
    origin: [0, 0.075 m, 0]   # across, the strip's own y range (its frame's 75 .. 325 mm)
    # 2.4 m long: the machine is 0.74 m from its straight blades' tips to the board, and
    # tilth's wall margins (3 working depths) want 0.55 m behind it and 0.63 m ahead of it
    # for the statistics window.
    size: [2.4 m, 0.25 m, 0.45 m]
    material: steel
    walls: periodic_y
  fill:
    material: soil
    radius: 8 mm
    height: 0.33 m            # settles to about 0.26 m: the shovels' tips (180 mm down) in soil
    settle: {energy_per_particle: 1e-7 J, max_time: 1.0 s}
  file: ../out/beds/m2_strip_unbonded_2400x250.tbed

machine:
  urdf: ../models/m2_rotor/m2_strip.urdf
  height_from: surface
  position: [-0.32 m, 0, 245 mm - $depth]   # the rotor's 310 mm straight blades outside the bed
  drives:
    rotor: {joint: rotor, speed: $rotor_speed, max_torque: 2000 N*m}
  contacts:
    rotor: {material: steel}
    frame: {material: steel}
  hitch:
    speed: $forward_speed
    vertical: held

output:
  log_every: 5 ms
  stats_from: 1.9 s           # the whole machine in the bed, clear of both end walls
  frames:
    every: 0.2 s
    width: 1280
    height: 720
    camera: side
