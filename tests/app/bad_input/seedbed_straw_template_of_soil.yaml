# metrics.seedbed names a template of soil as the standing straw.
tilth: 1
time:
  end: 0.001 s
bed:
  dt: 1e-5 s
  materials:
    soil: {density: 2315 kg/m^3, shear_modulus: 1.82e6 Pa, poisson: 0.37}
    straw: {density: 241 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.40}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    straw-straw: {restitution: 0.3, friction: 0.146, rolling_friction: 0.104}
    soil-straw: {restitution: 0.50, friction: 0.50, rolling_friction: 0.05}
  bin: {size: [1.0 m, 0.3 m, 0.3 m], material: soil}
  fill: {material: soil, radius: 8 mm, height: 0.1 m}
  templates:
    clod: {material: soil, spheres: 3, radius: 8 mm, length: 48 mm}
metrics:
  seedbed: {soil: soil, straw: straw, standing: clod, from: 0.1 m, to: 0.9 m, square: 0.5 m, bands: {a: {y: 0.15 m}}}
