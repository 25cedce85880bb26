# SPEC's fast-rotor extreme (issue 12): a rotor at 2000 r/min (M4's crushing rotor runs at
# 1800-2200 r/min, its 250 mm tips at 52 m/s) cutting the M1 soil. The rotor here is the rig
# wheel, a 400 mm steel cylinder (models/rigs/wheel.urdf), its rim at 42 m/s, pulled at 1 m/s
# into a small bin of M1 soil with its rim 20 mm deep, for 60 ms. At SPEC M1's step
# (2.5e-4 s) its surface slides a whole sphere radius past the soil per step and tilth stops
# the run with the step that would do; the default here, 2.5e-6 s, is where the rotor's
# torque converged (within 1.7 % of 1.25e-6 s: scenes/studies/rotor_time_step.yaml,
# docs/trade-off.md). The wheel is larger than the bin, so the run warns that it is at the
# end wall: the scene measures the step a 42 m/s rim needs, not a field torque.
#   tilth run scenes/rotor_2000rpm.yaml
#   tilth run scenes/rotor_2000rpm.yaml --set bed.dt=2.5e-4s      (refused, exit 3)
tilth: 1
name: rotor_2000rpm

params:
  rotor_speed: 2000 rpm

time:
  end: 0.06 s
  coupling: 1

bed:
  dt: 2.5e-6 s
  prepare_dt: 2.5e-4 s        # the bed settles at SPEC M1's step; the rotor needs the fine one
  materials:                  # SPEC M1
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
    steel: {density: 7861 kg/m^3, shear_modulus: 7.9e10 Pa, poisson: 0.30}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
    soil-steel: {restitution: 0.25, friction: 0.81, rolling_friction: 0.22}
  bin: {size: [0.3 m, 0.15 m, 0.2 m], material: steel}
  fill: {material: soil, radius: 10 mm, height: 0.08 m, settle: {max_time: 0.2 s}}
  # Soil struck at 40 m/s overlaps deeply (0.48 of the radii sum measured): the default bound
  # 0.25 would stop the run at once. An assumption of this extreme, stated here.
  max_overlap: 0.5
  file: ../out/beds/rotor_bin_300x150.tbed

machine:
  urdf: ../models/rigs/wheel.urdf
  # Rim 20 mm below the settled surface (0.0597 m), in front of the bin at the start.
  position: [-0.1 m, 0.075 m, 0.24 m]
  drives: {wheel: {joint: wheel, speed: $rotor_speed, max_torque: 1e6 N*m}}
  contacts: {wheel: {material: steel}}
  hitch: {speed: 1 m/s, vertical: held}

output:
  log_every: 0.25 ms
  stats_from: 0.02 s          # the rim is fully in the soil
  # This extreme measures stability and the step the contact needs, not a field torque: the
  # rotor works next to the bin's entry wall throughout (tilth warns so) and never reaches a
  # steady cut.
  steady: {signals: []}
