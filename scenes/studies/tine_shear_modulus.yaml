# The common shortcut of a softer soil: the M1 soil's shear modulus (SPEC M1: 1 MPa) cut
# to a tenth and a hundredth, for the tine of scenes/tine_draft.yaml. The step stays a
# tenth of the Rayleigh time, which grows as 1/sqrt(G): 3.2 and 10 times longer steps.
# Each modulus settles its own bed (at the scene's prepare_dt) to SPEC M1's bulk density.
#   tilth study scenes/studies/tine_shear_modulus.yaml
tilth_study: 1
name: tine_shear_modulus
scene: ../tine_draft.yaml
vary:
  bed.materials.soil.shear_modulus: [1e6 Pa, 1e5 Pa, 1e4 Pa]
reference: {bed.materials.soil.shear_modulus: 1e6 Pa}
responses:
  draft: signals.hitch.draft.mean
  vertical: signals.hitch.vertical.mean
  bulk_density: bed.bulk_density_kg_m3
  sweep: run.max_mesh_sweep
threads: 1
