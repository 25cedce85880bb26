# The scene fuzz_checkpoint reads checkpoints against, and whose checkpoints seed it: a
# small bed (soil, liquid, straw clumps from a stream, droplets from another) and no machine,
# so that a checkpoint is a few kB and holds every optional part of the bed's state.
tilth: 1
name: fuzz_checkpoint
time: {end: 0.05 s}
bed:
  dt: 1.25e-4 s
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    liquid: {density: 1000 kg/m^3, shear_modulus: 1.0e4 Pa, poisson: 0.5}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
    straw: {density: 640 kg/m^3, shear_modulus: 5.0e6 Pa, poisson: 0.33}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
    liquid-soil: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-liquid: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-steel: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    soil-straw: {restitution: 0.31, friction: 0.50, rolling_friction: 0.29}
    straw-steel: {restitution: 0.24, friction: 0.56, rolling_friction: 0.23}
    straw-straw: {restitution: 0.22, friction: 0.64, rolling_friction: 0.37}
    liquid-straw: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
  bin: {size: [0.1 m, 0.1 m, 0.2 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.04 m, settle: {max_time: 0.05 s}}
  liquid: {material: liquid}
  templates:
    straw: {material: straw, spheres: 3, radius: 10 mm, length: 60 mm}
  sources:
    rain:
      material: liquid
      radius: 4 mm
      region: {lo: [0.01 m, 0.01 m, 0.08 m], hi: [0.09 m, 0.09 m, 0.11 m]}
      rate: 400 Hz
      velocity: [0, 0, -1 m/s]
    straw:
      template: straw
      region: {lo: [0.01 m, 0.01 m, 0.12 m], hi: [0.09 m, 0.09 m, 0.195 m]}
      rate: 100 Hz
output: {log_every: 5 ms, checkpoint_every: 0.01 s}
