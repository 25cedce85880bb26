# SPEC M2's pass, one strip of the machine: the rotor strip (models/m2_rotor/m2_strip.urdf:
# one seedbed band with its shovel and the stubble band beside it, 250 mm) in a bed that
# repeats across (bin.walls: periodic_y) and stands for the 2300 mm width, with SPEC's
# straw (stubble and lying, 1 kg/m^2) on it, SPEC's fertiliser stream down the shovel's
# tube, and SPEC M2's seedbed metrics in summary.json (metrics.seedbed). Rotor 345 r/min
# up-cut, 2.5 km/h, tillage depth 150 mm (the rotor axis 95 mm above the surface).
# NOT SPEC's soil: the soil here is unbonded (SPEC's density and moduli, M1's soil-soil
# pair), and the stubble is not rooted: it stands at the start and falls. SPEC's bond set
# does not yet give a soil these contacts can cut (docs/bonds.md "SPEC M2's bonded soil",
# docs/models/m2_rotor.md): with it (the --set below, SPEC's "8 mm" read as the radius)
# the run stops at 0.24 s with two soil spheres half their radii's sum into each other,
# and at 0.48 s with bed.max_overlap 0.75, a soil sphere 0.9 of its radius into a blade
# (about to pass through it: soil carried up, still bonded, struck at the top). So the
# clods are all loose spheres here (soil_fine_share 1): issue 14.
# The pass reaches its end (4.2 s, 36 min here, 2 threads) since the parts hold spheres
# pushed past their surface (docs/physics-mesh.md "Held faces": 190 particle-steps on the
# rotor, deepest 1.12 of a radius, counted in summary.json) and with bed.max_overlap 0.75
# below: with 0.5 it stopped at 2.344 s on a soil and a straw sphere pressed half their
# radii's sum into each other by a blade (SPEC's soft straw, G 1 MPa). Without a hood the
# up-cut rotor throws the tilled layer ahead of it and carries straw out of the sampled
# squares: read the burying rate with its straw balance (summary.json warnings).
#   tilth prepare scenes/m2_rotor.yaml      (once: fills, settles, strews; 108 s)
#   tilth run scenes/m2_rotor.yaml      (the whole pass: 36 min here, 2 threads)
# SPEC's bond set on the same bed (stops as said):
#   tilth run scenes/m2_rotor.yaml --set 'bed.bonds={material: soil, cross: straw,
#     normal_stiffness: 1.723e8 N/m^3, shear_stiffness: 9.075e7 N/m^3,
#     normal_strength: 221.5 kPa, shear_strength: 221.5 kPa, radius: 9.5 mm,
#     contact_radius: 8.2 mm, at: 0 s}'
tilth: 1
name: m2_rotor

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
  # The rotor's axis from -0.32 m to 2.6 m: the levelling board (420 mm behind the axis)
  # ends 0.13 m past the worked stretch's end (2.05 m).
  end: 4.2 s
  coupling: 10

bed:
  # The fertiliser's 1.85 mm granules allow 1.45e-5 s; the blades' tips, sweeping 14 m/s
  # (310 mm at 345 r/min plus travel), move 0.025 of a soil radius per step (tilth warns
  # above 0.03, docs/trade-off.md); SPEC's bonds would allow 3.1e-5 s.
  dt: 1.4e-5 s
  prepare_dt: 6e-5 s          # the straw (6 mm, G 1 MPa) allows 9.3e-5 s
  # SPEC's soft straw pressed into soil by a blade reaches 0.5 of the radii's sum (the
  # default bound stopped the pass at 2.344 s); 0.75 lets the pass finish (docs/models/m2_rotor.md).
  max_overlap: 0.75
  materials:                  # SPEC M2
    soil: {density: 2315 kg/m^3, shear_modulus: 1.82e6 Pa, poisson: 0.37}
    straw: {density: 241 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.40}
    fertiliser: {density: 1357 kg/m^3, shear_modulus: 3.48e7 Pa, poisson: 0.25}
    steel: {density: 7850 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}    # M1's (assumed)
    straw-straw: {restitution: 0.3, friction: 0.146, rolling_friction: 0.104} # SPEC M3
    soil-straw: {restitution: 0.50, friction: 0.50, rolling_friction: 0.05}   # SPEC M2
    soil-steel: {restitution: 0.422, friction: 0.482, rolling_friction: 0.222} # SPEC M2
    straw-steel: {restitution: 0.30, friction: 0.30, rolling_friction: 0.01}  # SPEC M2
    soil-fertiliser: {restitution: 0.02, friction: 1.25, rolling_friction: 1.24}   # SPEC M2
    straw-fertiliser: {restitution: 0.02, friction: 1.25, rolling_friction: 1.24}  # SPEC M2
    fertiliser-steel: {restitution: 0.32, friction: 0.57, rolling_friction: 0.28}  # SPEC M2
    # not in SPEC: the granules' own pair taken as fertiliser-steel's (assumed)
    fertiliser-fertiliser: {restitution: 0.32, friction: 0.57, rolling_friction: 0.28}
  bin:
    origin: [0, 0.075 m, 0]   # across, the strip's own y range (its frame's 75 .. 325 mm)
    # 3.3 m long: the rotor's axis ends 2.6 m in, 0.7 m from the end wall (tilth's margin
    # ahead of a tool: 3 working depths beyond the straight blades' 310 mm reach).
    size: [3.3 m, 0.25 m, 0.45 m]
    material: steel
    walls: periodic_y
  fill:
    material: soil
    radius: 8 mm              # SPEC M2's "8 mm" read as the radius (docs/decisions.md)
    height: 0.33 m            # settles to about 0.26 m: the shovels' tips (180 mm down) in soil
    cube: 100 mm
    settle: {energy_per_particle: 1e-7 J, max_time: 1.0 s}
  templates:                  # SPEC M2 straw: 11 spheres of 6 mm radius in a line
    stubble: {material: straw, spheres: 11, radius: 6 mm, length: 132 mm}
    lying: {material: straw, spheres: 11, radius: 6 mm, length: 132 mm}
  strew:
    # 1 kg/m^2 in all (SPEC's fields: 0.76-3.43 kg/m^2), half standing, half lying.
    stubble: {template: stubble, mass_per_area: 0.5 kg/m^2, orientation: upright, seed: 11}
    lying: {template: lying, mass_per_area: 0.5 kg/m^2, orientation: lying, seed: 12}
  file: ../out/beds/m2_rotor_3300x250.tbed
  sources:
    # SPEC M2: 3.7 mm granules (sd 0.05 mm), 418 per second at the shovel's inlet, 2.8 m/s
    # down its tube; from 1 s (the shovel in the bed from 0.82 s) to the end.
    fertiliser:
      material: fertiliser
      radius: 1.85 mm
      radius_sd: 0.025 mm
      link: frame
      region: {lo: [-0.317 m, 0.118 m, 0.13 m], hi: [-0.302 m, 0.132 m, 0.18 m]}
      velocity: [0, 0, -2.8 m/s]
      rate: 418 Hz
      start: 1 s
      seed: 5

machine:
  urdf: ../models/m2_rotor/m2_strip.urdf
  repeat_y: 250 mm            # one seedbed and one stubble band: the bed is one strip wide
  height_from: surface
  position: [-0.32 m, 0, 245 mm - $depth]   # the rotor's 310 mm straight blades outside the bed
  drives:
    rotor: {joint: rotor, speed: $rotor_speed, max_torque: 5000 N*m}
  contacts:
    rotor: {material: steel}
    frame: {material: steel}
  hitch:
    speed: $forward_speed
    vertical: held

metrics:
  # SPEC M2's metrics over the worked stretch x = 0.55 .. 2.05 m: clear of the start wall
  # by tilth's margin, and all of it behind the levelling board at the end.
  seedbed:
    soil: soil
    straw: straw
    standing: stubble
    lying: lying
    from: 0.55 m
    to: 2.05 m
    samples: 5                # SPEC: 5 random 500 x 500 mm squares (across: the 250 mm strip)
    seed: 1
    fertiliser: {material: fertiliser, rows: {shovel: {y: 0.125 m}}}
    bands:
      seedbed: {y: 0.125 m}   # the seedbed band's centre line (75 .. 175 mm)
      stubble: {y: 0.25 m}    # the stubble band's (175 .. 325 mm)

output:
  log_every: 5 ms
  stats_from: 1.9 s           # the whole machine in the bed, clear of the start wall
  frames:
    every: 0.5 s
    width: 1280
    height: 720
    camera: side
    color: layer
  snapshots:
    every: 1 s
