# Dense-bed benchmark (issue 3), tilth's side as a scene: 87,120 spheres of radius 10 mm of
# the M1 soil (SPEC M1 soil-soil pair) on a jittered cubic lattice (pitch 2.1 r, jitter
# +/-0.04 r) in a 1.4 x 1.4 m box with walls, filled to 0.42 m, dt 2.5e-4 s.
# The timed comparison with LIGGGHTS (tools/bench/dense_bed/run.sh) builds the very same
# positions from tools/bench/common/dense_bed_lattice.h; this scene's fill makes the same
# lattice (66 x 66 x 20) with its own jitter draw, for running and rendering it as a scene.
#   tilth check scenes/bench/dense_bed.yaml        (what it holds and costs)
#   tilth run scenes/bench/dense_bed.yaml          (4000 steps: 3000 settling + 1000)
tilth: 1
name: dense_bed

time:
  end: 1 s                    # 4000 steps of 2.5e-4 s

bed:
  dt: 2.5e-4 s
  materials:
    soil: {density: 2300 kg/m^3, shear_modulus: 1.0e6 Pa, poisson: 0.38}
  pairs:
    soil-soil: {restitution: 0.37, friction: 0.44, rolling_friction: 0.12}
  bin:
    origin: [0, 0, 0]
    size: [1.4 m, 1.4 m, 0.6 m]
    material: soil            # the benchmark's walls are of the particles' material
  fill:
    material: soil
    radius: 10 mm
    height: 0.42 m
    pitch_factor: 2.1
    jitter: 0.04
    settle: {max_time: 0 s}   # no settling before the run: the run itself settles the bed

output:
  log_every: 25 ms
