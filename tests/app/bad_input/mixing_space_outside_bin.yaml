# The mixing index's sampling space reaches past the bin's end (x 0.05 .. 0.25 m in a 0.2 m bin).
time:
  end: 0.1 s
bed:
  dt: auto
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
    liquid: {density: 1000 kg/m^3, shear_modulus: 1.0e4 Pa, poisson: 0.5}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
    liquid-soil: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-steel: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
    liquid-liquid: {restitution: 0.01, friction: 0.01, rolling_friction: 0.01}
  bin:
    size: [0.2 m, 0.2 m, 0.2 m]
    material: steel
  fill: {material: soil, radius: 10 mm, height: 0.1 m}
  liquid: {material: liquid}
metrics:
  mixing_index:
    length: 200 mm
    width: 100 mm
    depth: 50 mm
    cells_along: 4
    cells_across: 2
    spaces:
      a: {x: 0.15 m, y: 0.1 m}
