# The periodic strip against the walled bin (issue 14): scenes/periodic_tine_strip.yaml (one
# tine in a 200 mm strip that repeats across) for three fill seeds. Its draft per metre of
# width is compared with scenes/studies/tine_row_walled_seeds.yaml's (three tines 200 mm
# apart in a 600 mm walled bin), docs/physics-mesh.md "Periodic beds".
#   tilth study scenes/studies/periodic_strip_check.yaml
tilth_study: 1
name: periodic_strip_check
scene: ../periodic_tine_strip.yaml
vary:
  seed: [1, 2, 3]
reference: {seed: 1}
responses:
  draft: signals.hitch.draft.mean
  vertical: signals.hitch.vertical.mean
  surface: bed.surface_m
  bulk_density: bed.bulk_density_kg_m3
  particles: bed.particles
threads: 1
