# SPEC M1 whole: the tossing-type straw decomposition machine (models/m1_machine: six
# crank-rocker shovel units on one crankshaft, the straw-blocking grid, the press roller on
# its swinging arm) pulled through the full 7 x 2 m soil bin with chopped straw, spraying
# the liquid agent from its 18 nozzles, and SPEC's mixing index on the three sampling
# spaces at the end (issue 15; docs/models/m1_machine.md has the assumptions and costs).
#   tilth prepare scenes/m1_machine.yaml   (once: fill, settle, strew; minutes)
#   tilth check scenes/m1_machine.yaml     (what it will cost, before starting)
#   tilth run scenes/m1_machine.yaml
# The shorter variants of docs/models/m1_machine.md are this scene with --set.
tilth: 1
name: m1_machine

params:
  crank_speed: 180 rpm        # SPEC M1: PTO 540 r/min / 3
  forward_speed: 0.83 m/s     # SPEC M1
  depth: 150 mm               # SPEC M1 working depth: deepest point of the shovel tips E
  # Tip E is 661.3 mm below the crank axis at its lowest (docs/models/m1_tossing.md).
  tip_below_crank: 661.3 mm
  bin_length: 7.0 m           # SPEC M1
  bin_width: 2.0 m            # SPEC M1
  machine_y: 1.0 m            # the machine's centre across the bin
  soil_start: 0.3 m           # the soil's free start face, after the bin's start wall

time:
  # The pass: the crank axis from 0.4 m before the bin until the tips (0.37 m ahead of it)
  # are 3 working depths (0.45 m) from the end wall: 6.58 m at 0.83 m/s. SPEC's 20 s would
  # be 16.6 m of travel in a 7 m bin (docs/models/m1_machine.md, "The bin's ends").
  end: 7.9 s
  coupling: 1                 # Bullet with every DEM step
  solver_iterations: 50
  loop_erp: 0.8

bed:
  # Half SPEC M1's 2.5e-4 s, for the straw (scenes/m1_unit_straw.yaml says why); the
  # preparation too (tilth refuses 2.5e-4 s for straw: above its stable limit).
  dt: 1.25e-4 s
  materials:                  # SPEC M1
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    straw: {density: 640 kg/m^3, shear_modulus: 5.0e6 Pa, poisson: 0.33}
    liquid: {density: 1000 kg/m^3, shear_modulus: 1.0e4 Pa, poisson: 0.5}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:                      # SPEC M1
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    straw-straw: {restitution: 0.22, friction: 0.64, rolling_friction: 0.37}
    soil-straw: {restitution: 0.31, friction: 0.50, rolling_friction: 0.29}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
    straw-steel: {restitution: 0.24, friction: 0.56, rolling_friction: 0.23}
    liquid-soil: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-straw: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-steel: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-liquid: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
  bin:
    size: [$bin_length, $bin_width, 0.5 m]   # SPEC: 7000 x 2000 x 350 mm of soil
    material: steel
  fill:
    material: soil
    radius: 10 mm             # SPEC M1
    # The lattice to 0.44 m (settles to about the 350 mm of soil), from 0.3 m after the
    # start wall: a free soil face, not soil against the wall, where the shovels' first
    # backward strokes squeezed it into the wall beyond what the contact carries
    # (docs/models/m1_machine.md, "The bin's ends").
    region: {lo: [$soil_start, 0, 0], hi: [$bin_length, $bin_width, 0.44 m]}
    bulk_density: 1353 kg/m^3 # SPEC M1, reached by adjusting the particle density
    cube: 300 mm              # SPEC M1: checked in 300 mm cubes
    settle: {energy_per_particle: 1e-7 J, max_time: 1.5 s}
  templates:
    straw: {material: straw, spheres: 5, radius: 10 mm, length: 100 mm}   # SPEC M1
  strew:
    straw: {template: straw, mass_per_area: 0.3 kg/m^2}                  # SPEC M1
  # The SPEC M1 liquid-transfer model with its values (the defaults of bed.liquid).
  liquid: {material: liquid}
  max_overlap: 0.5
  file: ../out/beds/m1_machine_7000x2000.tbed

machine:
  urdf: ../models/m1_machine/m1_machine.urdf
  height_from: surface       # heights from the bed's surface (99th percentile of the tops)
  position: [-0.4 m, $machine_y, -$depth + $tip_below_crank]
  drives:
    # One crankshaft: the six cranks keyed at their phases (in the URDF), held together.
    crankshaft:
      joints: [crank_1, crank_2, crank_3, crank_4, crank_5, crank_6]
      speed: $crank_speed
      max_torque: 5000 N*m
  loops:
    C_1: {link_a: coupler_1, point_a: [0.314 m, 0, 0], link_b: rocker_1, point_b: [0.314 m, 0, 0]}
    C_2: {link_a: coupler_2, point_a: [0.314 m, 0, 0], link_b: rocker_2, point_b: [0.314 m, 0, 0]}
    C_3: {link_a: coupler_3, point_a: [0.314 m, 0, 0], link_b: rocker_3, point_b: [0.314 m, 0, 0]}
    C_4: {link_a: coupler_4, point_a: [0.314 m, 0, 0], link_b: rocker_4, point_b: [0.314 m, 0, 0]}
    C_5: {link_a: coupler_5, point_a: [0.314 m, 0, 0], link_b: rocker_5, point_b: [0.314 m, 0, 0]}
    C_6: {link_a: coupler_6, point_a: [0.314 m, 0, 0], link_b: rocker_6, point_b: [0.314 m, 0, 0]}
  contacts:
    coupler_1: {material: steel}
    coupler_2: {material: steel}
    coupler_3: {material: steel}
    coupler_4: {material: steel}
    coupler_5: {material: steel}
    coupler_6: {material: steel}
    grid: {material: steel}
    roller: {material: steel}
  # SPEC M1: the bottom line's three valves, switched by a 2000-count encoder on the
  # crankshaft (read on crank_3, a pair-1 crank), one 120 deg window (667 counts) each in
  # turn; valve 1 feeds the innermost pair (units 3, 4), valve 3 the outermost (1, 6).
  valves:
    bottom:
      encoder: {joint: crank_3, counts: 2000}
      windows:
        valve_1: {from: 0, to: 667}
        valve_2: {from: 667, to: 1334}
        valve_3: {from: 1334, to: 2000}
  # SPEC M1's 18 flat-fan nozzles (65 deg, 2.8 mm orifice, 0.03 kg/s, 5 mm liquid
  # particles; 4.9 m/s from the flow through the orifice), one per unit on each line.
  # Positions are assumptions (SPEC gives none; docs/models/m1_machine.md): top behind the
  # grid spraying down on the soil thrown through it, middle in front of the grid spraying
  # the straw it catches, bottom over each shovel's path (as scenes/m1_unit_spray.yaml).
  nozzles:
    top_1: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [-0.6 m, -0.5625 m, -0.3 m], direction: [0, 0, -1], seed: 1}
    top_2: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [-0.6 m, -0.3375 m, -0.3 m], direction: [0, 0, -1], seed: 2}
    top_3: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [-0.6 m, -0.1125 m, -0.3 m], direction: [0, 0, -1], seed: 3}
    top_4: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [-0.6 m, 0.1125 m, -0.3 m], direction: [0, 0, -1], seed: 4}
    top_5: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [-0.6 m, 0.3375 m, -0.3 m], direction: [0, 0, -1], seed: 5}
    top_6: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [-0.6 m, 0.5625 m, -0.3 m], direction: [0, 0, -1], seed: 6}
    middle_1: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [-0.3 m, -0.5625 m, -0.2 m], direction: [-0.6, 0, -0.8], seed: 11}
    middle_2: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [-0.3 m, -0.3375 m, -0.2 m], direction: [-0.6, 0, -0.8], seed: 12}
    middle_3: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [-0.3 m, -0.1125 m, -0.2 m], direction: [-0.6, 0, -0.8], seed: 13}
    middle_4: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [-0.3 m, 0.1125 m, -0.2 m], direction: [-0.6, 0, -0.8], seed: 14}
    middle_5: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [-0.3 m, 0.3375 m, -0.2 m], direction: [-0.6, 0, -0.8], seed: 15}
    middle_6: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [-0.3 m, 0.5625 m, -0.2 m], direction: [-0.6, 0, -0.8], seed: 16}
    bottom_1: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [0.05 m, -0.6725 m, -0.45 m], direction: [0, 0.5, -0.866], valve: valve_3, seed: 21}
    bottom_2: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [0.05 m, -0.4475 m, -0.45 m], direction: [0, 0.5, -0.866], valve: valve_2, seed: 22}
    bottom_3: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [0.05 m, -0.2225 m, -0.45 m], direction: [0, 0.5, -0.866], valve: valve_1, seed: 23}
    bottom_4: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [0.05 m, 0.0025 m, -0.45 m], direction: [0, 0.5, -0.866], valve: valve_1, seed: 24}
    bottom_5: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [0.05 m, 0.2275 m, -0.45 m], direction: [0, 0.5, -0.866], valve: valve_2, seed: 25}
    bottom_6: {link: frame, material: liquid, mass_rate: 0.03 kg/s, speed: 4.9 m/s, position: [0.05 m, 0.4525 m, -0.45 m], direction: [0, 0.5, -0.866], valve: valve_3, seed: 26}
  hitch:
    speed: $forward_speed
    vertical: held

metrics:
  # SPEC M1: three 1475 x 340 mm spaces 2000 mm apart along travel about the bin's middle,
  # 20 x 5 cells, the 100 mm cover layer; soil counted (a straw clump is one particle of
  # five spheres: counted by sphere it would weigh five times).
  mixing_index:
    materials: [soil]
    spaces:
      front: {x: 1.5 m, y: $machine_y}
      middle: {x: 3.5 m, y: $machine_y}
      back: {x: 5.5 m, y: $machine_y}

output:
  log_every: 10 ms
  stats_from: 2.5 s           # the roller on the soil and clear of the start wall
  rollers:
    roller: {radius: 150 mm}
  frames:
    every: 0.5 s
    width: 1280
    height: 720
    camera: side
    color: liquid
    slab: {normal: [0, 1, 0], from: 0.9 m, to: 1.1 m}   # through the middle two units
