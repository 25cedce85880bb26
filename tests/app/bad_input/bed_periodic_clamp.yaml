# A clamp in a bed periodic in y (bin.walls: periodic_y): refused (a clamp does not wrap).
tilth: 1
time:
  end: 0.0001 s
bed:
  dt: 5e-7 s
  materials:
    straw: {density: 241 kg/m^3, shear_modulus: 1e6 Pa, poisson: 0.4}
    steel: {density: 7865 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.3}
  pairs:
    straw-straw: {restitution: 0.3, friction: 0.146}
    straw-steel: {restitution: 0.3, friction: 0.164}
  bin: {origin: [-0.1 m, -0.02 m, -0.03 m], size: [0.2 m, 0.04 m, 0.05 m], material: steel, walls: periodic_y}
  tube: {material: straw, radius: 0.4 mm, length: 20 mm, outer_diameter: 6.93 mm, wall: 0.79 mm, rings: 25, per_ring: 24, centre: [0, 0, 5 mm]}
  clamps:
    left:
      region: {lo: [-11 mm, -5 mm, 4 mm], hi: [-9 mm, 5 mm, 6 mm]}
