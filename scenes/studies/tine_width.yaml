# The simulated width for the tine of scenes/tine_draft.yaml: the 2.0 m bin 0.4, 0.6 (the
# scene's) and 1.0 m wide, the tine along its middle. A narrower strip is cheaper; how
# much of the failure zone the side walls then hold up is what this measures. Each width
# settles its own bed.
#   tilth study scenes/studies/tine_width.yaml
tilth_study: 1
name: tine_width
scene: ../tine_draft.yaml
vary:
  bin_width: [0.6 m, 0.4 m, 1.0 m]
reference: {bin_width: 1.0 m}
responses:
  draft: signals.hitch.draft.mean
  vertical: signals.hitch.vertical.mean
  particles: bed.particles
  bulk_density: bed.bulk_density_kg_m3
threads: 1
