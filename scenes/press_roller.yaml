# A passive press roller (300 mm, 400 mm long) on a swinging arm with two limit stops,
# pulled over a settled bed of the M1 soil (issue 4). The roller turns by contact alone;
# the log has its speed, its slip against the forward speed (roller.slip = 1 - omega R / v),
# its sinkage below the starting surface (roller.sinkage) and the vertical load the soil
# carries (roller.soil_fz). The passive roller spins up over its first metre (slip 0.9 at
# entry, 0.3 at 1.2 s): in the former 1.6 m bin the 0.7-1.4 s window held only that
# transient (draft 326 -> 215 N, warned not steady). The 3.0 m bin and the 1.6-2.6 s window
# hold its steady pass: draft 193 N, its two halves 1 standard error apart (2026-12-17).
#   tilth run scenes/press_roller.yaml
tilth: 1
name: press_roller

params:
  forward_speed: 1 m/s
  gap: 10 mm                  # the roller starts this far above the surface

time:
  end: 2.6 s
  coupling: 1

bed:
  dt: 2.5e-4 s               # SPEC M1
  materials:                 # SPEC M1 (soil before the bulk-density adjustment)
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
  bin:
    size: [3.0 m, 0.6 m, 0.4 m]   # assumption: 0.6 m wide keeps the failure zone off the walls
    material: steel
  fill:
    material: soil
    radius: 10 mm            # SPEC M1 soil sphere
    height: 0.26 m           # lattice height that settles to about 0.2 m
    bulk_density: 1353 kg/m^3  # SPEC M1 field bulk density, reached by the particle density
    cube: 150 mm             # assumption: 150 mm cubes fit the 0.2 m deep strip (M1 used 300 mm)
    settle: {energy_per_particle: 1e-7 J, max_time: 1.5 s}
  file: ../out/beds/m1_soil_strip_3000x600.tbed

machine:
  urdf: ../models/rigs/press_roller.urdf
  # Frame origin = arm pivot; the roller's bottom is 0.400 m below it at the zero pose and
  # its axle 0.433 m behind it (docs/models/rigs.md): the roller starts outside the bin.
  height_from: surface       # heights from the bed's surface (99th percentile of the tops)
  position: [0.25 m, 0.3 m, 0.400 m + $gap]
  contacts:
    roller: {material: steel}
  hitch:
    speed: $forward_speed
    vertical: held

output:
  log_every: 5 ms
  stats_from: 1.6 s           # the roller is 1.4 m into the bed and has spun up: the steady part
  rollers:
    roller: {radius: 150 mm}
