# SPEC M4's first factor (issue 13): wheel speed 300/400/500 r/min with 4 blades, three
# repeats each (the stalk streams' seeds): 9 runs of scenes/m4_side_throw.yaml. One thread per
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
# The wheel alone (duct_share 1: the feed made in the duct over the wheel, the conveyor
# empty), which throws steadily from about 0.4 s, so the sampled stretch starts at 2 m and
# the run ends at 3.6 s, when the stretch's stalk has landed. What this trade costs against
# the whole machine is measured in docs/models/m4_side_throw.md ("Cost"); for the whole
# machine leave out every key of set: but output.frames.every (about 50 min a run).
# dt 0.2 T_R: the wheel alone ran to its end at it (run W3), the whole machine needs the
# scene's 0.1 (its jam at the flights). The first seed's runs were made with these values
# as the scene's defaults then (2026-12-18: dt 0.2 T_R, statistics from 1.2 s), so a resume
# runs them again, to the same result.
set:
  duct_share: 1
  bed.dt: 0.2 rayleigh
  output.stats_from: 1.2 s
  metrics.throwing.along_from: 2.0 m
  time.end: 3.6 s
  output.frames.every: 1 s
threads: 1
