# SPEC M4's device with its factory placed past the bin's end: refused at the stream.
tilth: 1
params:
  blades: 4
  wheel_speed: 400 rpm
param_limits:
  blades: {min: 2, max: 4}
  wheel_speed: {above: 0 rpm}
time:
  end: 0.01 s
bed:
  dt: 0.2 rayleigh
  materials:
    stalk: {density: 1350 kg/m^3, shear_modulus: 6.9e7 Pa, poisson: 0.35}
    steel: {density: 7850 kg/m^3, shear_modulus: 79.4e9 Pa, poisson: 0.30}
  pairs:
    stalk-stalk: {restitution: 0.45, friction: 0.5, rolling_friction: 0.05}
    stalk-steel: {restitution: 0.5, friction: 0.45, rolling_friction: 0.05}
  bin: {origin: [-1 m, -1 m, 0], size: [3 m, 3 m, 1 m], material: steel, walls: floor}
  templates:
    stalk: {material: stalk, spheres: 12, radius: 3.5 mm, length: 126 mm}
  sources:
    factory:
      link: frame
      template: stalk
      place: centres
      region: {lo: [2.5 m, -0.15 m, 0.12 m], hi: [2.6 m, 0.15 m, 0.22 m]}
      mass_rate: 0.7 kg/s
machine:
  urdf: ../../../models/m4_side_throw/m4_side_throw.urdf
  position: [0, 0, 0.65 m]
  patterns:
    blades: {link: blade, count: $blades}
  drives:
    wheel: {joint: wheel, speed: $wheel_speed, max_torque: 1000 N*m}
  contacts:
    blade: {material: steel}
  hitch: {speed: 2.2 m/s, vertical: held}
