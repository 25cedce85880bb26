# The full M1 soil bin (SPEC M1): 7000 x 2000 x 350 mm of 10 mm spheres at the field's
# bulk density of 1353 kg/m^3 (reached by adjusting the particle density, checked in
# 300 mm cubes as the study did). Prepared once and saved; machine scenes that start from
# it name the same bed file.
#   tilth prepare scenes/m1_bin.yaml
tilth: 1
name: m1_bin

time:
  end: 0.05 s                 # a run of this scene only lets the prepared bed sit

bed:
  dt: 2.5e-4 s                # SPEC M1
  materials:                  # SPEC M1
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
  bin:
    size: [7.0 m, 2.0 m, 0.5 m]   # SPEC: 7000 x 2000 x 350 mm of soil; walls 0.5 m high
    material: steel
  fill:
    material: soil
    radius: 10 mm
    height: 0.44 m            # lattice height that settles to about the 350 mm of soil
    bulk_density: 1353 kg/m^3
    cube: 300 mm              # SPEC M1: checked in 300 mm cubes
    settle: {energy_per_particle: 1e-7 J, max_time: 1.5 s}
  file: ../out/beds/m1_bin_7000x2000.tbed

output:
  log_every: 10 ms
