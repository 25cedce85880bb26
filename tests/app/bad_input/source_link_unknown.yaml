# A stream that moves with a link the machine does not have.
tilth: 1
time:
  end: 0.1 s
bed:
  dt: 2.5e-4 s
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
  bin:
    size: [0.4 m, 0.2 m, 0.4 m]
    material: steel
  fill: {material: soil, radius: 10 mm, height: 0.1 m}
  sources:
    factory:
      link: hopper
      material: soil
      radius: 10 mm
      region: {lo: [0, 0, 0.1 m], hi: [0.1 m, 0.1 m, 0.2 m]}
      rate: 10 Hz
machine:
  urdf: ../../../models/rigs/block.urdf
  position: [0.1 m, 0.1 m, 0.3 m]
  hitch: {speed: 0.1 m/s, vertical: held}
