# SPEC M4's second factor (issue 13): 2/3/4 blades at 400 r/min, three
# repeats each (the factories' seeds): 9 runs of scenes/m4_side_throw.yaml. One thread per
# run, two at a time on this 2-core machine:
#   tilth study scenes/studies/m4_blades.yaml --jobs 2
# docs/models/m4_side_throw.md has the table and the wall time of each run.
tilth_study: 1
name: m4_blades
scene: ../m4_side_throw.yaml
# The seed varies slowest: a study stopped early (it resumes) has every level once first.
vary:
  seed: [1, 2, 3]
  blades: [2, 3, 4]
reference: {blades: 4, seed: 1}
responses:
  width: metrics.throwing_width_m
  uniformity: metrics.throwing_uniformity
  thrown: metrics.throwing_thrown_kg
  not_landed: metrics.not_landed_kg
  left_domain: metrics.left_domain_kg
  conveyor_torque: signals.conveyor.torque.mean
  wheel_torque: signals.wheel.torque.mean
  wall: run.wall_s
set: {output.frames.every: 1 s}
threads: 1
