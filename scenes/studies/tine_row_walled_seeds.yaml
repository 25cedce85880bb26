# The walled reference of scenes/studies/periodic_strip_check.yaml: three tines 200 mm apart
# in a 600 mm walled bin (scenes/tine_row_walled.yaml), the same three fill seeds; the draft
# is the row's, the middle tine's is in its log (tine_2.soil_fx).
#   tilth study scenes/studies/tine_row_walled_seeds.yaml
tilth_study: 1
name: tine_row_walled_seeds
scene: ../tine_row_walled.yaml
vary:
  seed: [1, 2, 3]
reference: {seed: 1}
responses:
  draft: signals.hitch.draft.mean
  vertical: signals.hitch.vertical.mean
  middle_tine_fx: signals.tine_2.soil_fx.mean
  surface: bed.surface_m
  bulk_density: bed.bulk_density_kg_m3
  particles: bed.particles
threads: 1
