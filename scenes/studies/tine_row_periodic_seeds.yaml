# The seam's own check (issue 14): the three-tine row of scenes/tine_row_walled.yaml in a
# 600 mm bed that repeats across (bin.walls: periodic_y), three fill seeds. With the seam
# right, each tine's draft is the one-tine 200 mm strip's (scenes/studies/
# periodic_strip_check.yaml): the same row of tines, with three periods in the bed or one.
#   tilth study scenes/studies/tine_row_periodic_seeds.yaml
tilth_study: 1
name: tine_row_periodic_seeds
scene: ../tine_row_walled.yaml
vary:
  seed: [1, 2, 3]
reference: {seed: 1}
set: {bed.bin.walls: periodic_y}
responses:
  draft: signals.hitch.draft.mean
  tine_1_fx: signals.tine_1.soil_fx.mean
  tine_2_fx: signals.tine_2.soil_fx.mean
  tine_3_fx: signals.tine_3.soil_fx.mean
  tine_2_fz: signals.tine_2.soil_fz.mean
  particles: bed.particles
threads: 1
