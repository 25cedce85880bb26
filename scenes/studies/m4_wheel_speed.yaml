# SPEC M4's first factor (issue 13): wheel speed 300/400/500 r/min with 4 blades, three
# repeats each (the factories' seeds): 9 runs of scenes/m4_side_throw.yaml. One thread per
# run, two at a time on this 2-core machine:
#   tilth study scenes/studies/m4_wheel_speed.yaml --jobs 2
# docs/models/m4_side_throw.md has the table and the wall time of each run.
tilth_study: 1
name: m4_wheel_speed
scene: ../m4_side_throw.yaml
# The seed varies slowest: a study stopped early (it resumes) has every level once first.
vary:
  seed: [1, 2, 3]
  wheel_speed: [300 rpm, 400 rpm, 500 rpm]
reference: {wheel_speed: 400 rpm, seed: 1}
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
