# SPEC M2's strip (one seedbed and one stubble band, 250 mm) in a periodic bed 300 mm wide:
# the seam would join a band to the wrong neighbour.
tilth: 1
time:
  end: 0.001 s
machine:
  urdf: ../../../models/m2_rotor/m2_strip.urdf
  repeat_y: 250 mm
  contacts:
    rotor: {material: steel}
bed:
  dt: 1e-5 s
  materials:
    soil: {density: 2315 kg/m^3, shear_modulus: 1.82e6 Pa, poisson: 0.37}
    steel: {density: 7850 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.422, friction: 0.482, rolling_friction: 0.222}
  bin: {origin: [0, 0.075 m, 0], size: [1.0 m, 0.3 m, 0.3 m], material: steel, walls: periodic_y}
  fill: {material: soil, radius: 8 mm, height: 0.1 m}
