# One tine of scenes/tine_draft.yaml in a strip 200 mm wide whose sides repeat
# (bin.walls: periodic_y): a row of tines 200 mm apart across an unbounded field. Its draft
# per metre of width is compared with the walled bin of three such tines,
# scenes/tine_row_walled.yaml (docs/physics-mesh.md, "Periodic beds").
#   tilth run scenes/periodic_tine_strip.yaml
#   tilth study scenes/studies/periodic_strip_check.yaml     (both, 3 seeds each)
tilth: 1
name: periodic_tine_strip

params:
  depth: 100 mm
  forward_speed: 1 m/s
  strip_width: 0.2 m         # the tines' spacing
  seed: 1

time:
  end: 1.5 s
  coupling: 1                # Bullet steps with every DEM step (6.25 kHz)

bed:
  # A tenth of the soil's Rayleigh time (1.6e-4 s): measured (scenes/studies/tine_time_step.yaml,
  # docs/trade-off.md), the mean draft is within 1 % of a run at 0.025 T_R; SPEC M1's 2.5e-4 s
  # is 8 % low. The bed is prepared at SPEC's step, so both share one bed file.
  dt: 0.1 rayleigh
  prepare_dt: 2.5e-4 s
  materials:                 # SPEC M1 (soil before the bulk-density adjustment)
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
  bin:
    # 2 m long: at its end (1.5 s) the tine is 0.54 m from the end wall, past the 3 working
    # depths (0.3 m at 100 mm; 0.45 m at 150 mm) within which the pushed soil reaches the
    # wall (the 1.6 m bin's draft climbed from 140 to 348 N over the last 0.1 s). Across,
    # the strip is one tine's share of the row: no side walls.
    size: [2.0 m, $strip_width, 0.4 m]
    material: steel
    walls: periodic_y         # the floor and the end walls; the sides repeat
  fill:
    material: soil
    radius: 10 mm            # SPEC M1 soil sphere
    height: 0.26 m           # lattice height that settles to about 0.2 m
    bulk_density: 1353 kg/m^3  # SPEC M1 field bulk density, reached by the particle density
    cube: 150 mm             # assumption: 150 mm cubes fit the 0.2 m deep strip (M1 used 300 mm)
    seed: $seed
    settle: {energy_per_particle: 1e-7 J, max_time: 1.5 s}
  file: ../out/beds/m1_soil_periodic_2000x200.tbed

machine:
  urdf: ../models/rigs/tine.urdf
  # Heights from the bed's own surface (99th percentile of the particle tops): the tine's
  # lower edge is held `depth` below it, on whatever bed the recipe settles to.
  height_from: surface
  position: [-0.05 m, $strip_width / 2, -$depth]   # outside the bin: the tine enters the bed
  contacts:
    tine: {material: steel}
  hitch:
    speed: $forward_speed
    vertical: held

output:
  log_every: 5 ms
  stats_from: 0.6 s          # the tine is 0.55 m into the bed: the steady part
