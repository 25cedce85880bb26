# More straw than fits above the bin: refused at the strew entry.
tilth: 1
time:
  end: 0.001 s
bed:
  dt: 1e-4 s
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    straw: {density: 640 kg/m^3, shear_modulus: 5.0e6 Pa, poisson: 0.33}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44}
    soil-straw: {restitution: 0.31, friction: 0.50}
    straw-straw: {restitution: 0.22, friction: 0.64}
  bin: {size: [0.3 m, 0.3 m, 0.2 m], material: soil}
  fill: {material: soil, radius: 10 mm, height: 0.05 m, settle: {max_time: 0 s}}
  templates:
    straw: {material: straw, spheres: 5, radius: 10 mm, length: 100 mm}
  strew:
    lying: {template: straw, mass_per_area: 500 kg/m^2}
