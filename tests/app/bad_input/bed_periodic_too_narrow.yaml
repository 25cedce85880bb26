# A periodic bed narrower than three neighbour cells of its 10 mm spheres (3 x 22.5 mm).
tilth: 1
time:
  end: 0.001 s
bed:
  dt: 1e-5 s
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1e6 Pa, poisson: 0.38}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
  bin: {size: [0.5 m, 0.06 m, 0.3 m], material: soil, walls: periodic_y}
  fill: {material: soil, radius: 10 mm, height: 0.1 m}
