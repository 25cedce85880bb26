# The Python API's test scene (tests/python): the 100 mm tine of models/rigs/tine.urdf
# pulled at 1 m/s into a small strip of the M1 soil (0.8 x 0.3 m, about 2500 spheres) at
# the working depth `depth`. Small so that a sweep of depths, run from Python and from the
# program, fits the test command; tilth's real tine study is scenes/tine_draft.yaml.
tilth: 1
name: python_tine

params:
  depth: 40 mm

time:
  end: 0.35 s
  coupling: 1

bed:
  dt: 2.5e-4 s
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
  bin:
    size: [0.8 m, 0.3 m, 0.3 m]
    material: steel
  fill:
    material: soil
    radius: 10 mm
    height: 0.12 m
    settle: {max_time: 0.3 s}
  file: ../../out/beds/python_tine_800x300.tbed   # the tests set their own

machine:
  urdf: ../../models/rigs/tine.urdf
  height_from: surface
  position: [-0.05 m, 0.15 m, -$depth]
  contacts:
    tine: {material: steel}
  hitch:
    speed: 1 m/s
    vertical: held

output:
  log_every: 5 ms
  stats_from: 0.15 s
