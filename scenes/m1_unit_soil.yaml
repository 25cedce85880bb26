# M1 tossing-type straw decomposition machine: one crank-rocker shovel unit working a
# settled strip of the M1 soil bin (issue 4). Crank at 180 r/min (540 r/min PTO through
# 3:1), pulled at 0.83 m/s, shovel tip reaching the rated 150 mm working depth (SPEC M1).
# Logs crank torque, draft and vertical hitch force; summary.json has their mean and peak
# over the steady part of the pass; frames/ shows a cut-away through the unit's plane.
# This is the default demo scene of README command 1.
#   tilth prepare scenes/m1_unit_soil.yaml   (once; tilth run also does it when needed)
#   tilth run scenes/m1_unit_soil.yaml --set depth=100mm
tilth: 1
name: m1_unit_soil

params:
  crank_speed: 180 rpm        # SPEC M1: PTO 540 r/min / 3
  forward_speed: 0.83 m/s     # SPEC M1
  depth: 150 mm               # SPEC M1 working depth: deepest point of the shovel tip E
  # Tip E is 661.3 mm below the crank centre A at its lowest (docs/models/m1_tossing.md).
  tip_below_crank: 661.3 mm

time:
  # 2.2 m of travel. Until 2.65 s the shovel stays 3 working depths from the strip's end wall;
  # a 3 s run carried the soil piled against it at its end (from 2.69 s, tilth warned).
  end: 2.65 s
  coupling: 1                 # Bullet with every DEM step (4 kHz)
  solver_iterations: 50
  loop_erp: 0.8

bed:
  # SPEC M1's step. Measured (scenes/studies/m1_unit_time_step.yaml, docs/trade-off.md): the
  # mean crank torque is 6.5 % below a run at 6.25e-5 s (draft 8 %); --set bed.dt=1.25e-4s
  # is within 2 % at 1.4 times the cost.
  dt: 2.5e-4 s
  materials:                  # SPEC M1
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:                      # SPEC M1
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
  bin:
    # A strip of the 7000 x 2000 x 350 mm M1 bin: 2.5 m long, 0.4 m wide (one unit's
    # 225 mm share of the 1350 mm width plus room for the soil it throws sideways; an
    # assumption), deep enough below the 150 mm working depth.
    size: [2.5 m, 0.4 m, 0.45 m]
    material: steel
  fill:
    material: soil
    radius: 10 mm             # SPEC M1
    height: 0.33 m            # lattice height that settles to about 0.26 m
    bulk_density: 1353 kg/m^3 # SPEC M1, reached by adjusting the particle density
    cube: 200 mm              # assumption: 300 mm cubes (SPEC) do not fit a 0.26 m deep strip
    settle: {energy_per_particle: 1e-7 J, max_time: 1.5 s}
  file: ../out/beds/m1_soil_strip_2500x400.tbed

machine:
  urdf: ../models/m1_tossing/m1_unit.urdf
  # Crank centre A 0.4 m behind the bin's start (the shovel starts outside the soil), on the
  # strip's centre line, high enough for the tip to reach `depth` below the surface.
  height_from: surface       # heights from the bed's surface (99th percentile of the tops)
  position: [-0.4 m, 0.2 m, -$depth + $tip_below_crank]
  drives:
    crank: {joint: crank, speed: $crank_speed, max_torque: 5000 N*m}
  loops:
    C: {link_a: coupler, point_a: [0.314 m, 0, 0], link_b: rocker, point_b: [0.314 m, 0, 0]}
  contacts:
    coupler: {material: steel}   # the shovel member is the only part that reaches the soil
  hitch:
    speed: $forward_speed
    vertical: held

output:
  log_every: 2.5 ms
  stats_from: 1.0 s           # the unit is 0.43 m into the strip: the steady part
  frames:
    every: 0.1 s
    width: 1280
    height: 720
    camera: side
    color: layer
    slab: {normal: [0, 1, 0], from: 0.12 m, to: 0.28 m}   # the unit's plane, cut away
