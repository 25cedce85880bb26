# M1 shovel unit in the soil strip with two of its spray nozzles and the SPEC M1
# liquid-transfer model (issue 6): the scene of m1_unit_soil.yaml plus the liquid agent,
# sprayed from a nozzle always open and one behind a valve open for 120 deg of the crank.
# The log has the liquid account (in flight, absorbed, spent droplets) and each nozzle's
# output; frames are coloured by liquid content.
#   tilth run scenes/m1_unit_spray.yaml
tilth: 1
name: m1_unit_spray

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
  dt: 2.5e-4 s                # SPEC M1
  materials:                  # SPEC M1
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
    liquid: {density: 1000 kg/m^3, shear_modulus: 1.0e4 Pa, poisson: 0.5}
  pairs:                      # SPEC M1
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
    liquid-soil: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-steel: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-liquid: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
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
  # The SPEC M1 liquid-transfer model with its values (the defaults of bed.liquid).
  liquid: {material: liquid}
  max_overlap: 0.5
  # Its own file: the liquid material is part of the bed's recipe.
  file: ../out/beds/m1_soil_strip_2500x400_wet.tbed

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
  # Two of the unit's nozzles (SPEC M1: flat fan, 65 deg, 2.8 mm orifice, 0.03 kg/s, 5 mm
  # liquid particles). Exit speed from the flow: 0.03 kg/s / 1000 kg/m^3 over the orifice's
  # 6.16 mm^2 = 4.9 m/s. Positions are an assumption (SPEC gives none): 60 mm above the
  # surface, ahead of the shovel's entry (top) and over its path (bottom), 110 mm to the
  # side of the unit's plane, i.e. 30 mm clear of the 160 mm shovel head (the shovel member
  # rises to hinge D's height, so a nozzle over its path would be struck: tilth stops such
  # a run), tilted 30 deg towards the path, fan across.
  nozzles:
    top:
      link: frame
      material: liquid
      position: [0.35 m, -0.11 m, -0.45 m]
      direction: [0, 0.5, -0.866]
      fan_axis: [0, 1, 0]
      mass_rate: 0.03 kg/s
      speed: 4.9 m/s
    bottom:
      link: frame
      material: liquid
      position: [0.05 m, -0.11 m, -0.45 m]
      direction: [0, 0.5, -0.866]
      fan_axis: [0, 1, 0]
      mass_rate: 0.03 kg/s
      speed: 4.9 m/s
      window: {joint: crank, from: 0 deg, to: 120 deg}   # SPEC M1: one 120 deg window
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
    color: liquid
    slab: {normal: [0, 1, 0], from: 0.12 m, to: 0.28 m}   # the unit's plane, cut away

# SPEC M1's mixing index on one sampling space of SPEC's size (1475 x 340 mm, 20 x 5
# cells, the 100 mm cover layer below the start surface and everything the shovel lifted
# above it), where the unit has worked the strip: x 0.26 .. 1.74 m, across its centre line.
# The study's three spaces need the full bin (issue 15); one unit's two nozzles wet less
# of the layer than the machine's 18 (summary.json metrics, mixing_index_cells.csv,
# mixing_index/centre.png).
metrics:
  mixing_index:
    materials: [soil]
    spaces:
      centre: {x: 1.0 m, y: 0.2 m}
