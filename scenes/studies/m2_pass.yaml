# What the M2 pass's answers cost (issue 14): scenes/m2_rotor.yaml's whole pass at the
# scene's time step (1.4e-5 s: the 1.85 mm fertiliser granules' limit, 1.45e-5 s) and at
# 1.0e-5 s, and the strip one and two periods wide (250 and 500 mm: the two-period bed is
# prepared by the study under OUT/beds/). Each run is a whole pass: 40-45 min at 2 threads
# here for the 250 mm strip, about twice that for 500 mm (docs/models/m2_rotor.md).
#   tilth study scenes/studies/m2_pass.yaml --plan
#   tilth study scenes/studies/m2_pass.yaml
tilth_study: 1
name: m2_pass
scene: ../m2_rotor.yaml
vary:
  bed.dt: [1.4e-5 s, 1.0e-5 s]
  bed.bin.size: ["[3.3 m, 0.25 m, 0.45 m]", "[3.3 m, 0.5 m, 0.45 m]"]
reference: {bed.dt: 1.0e-5 s, bed.bin.size: "[3.3 m, 0.5 m, 0.45 m]"}
responses:
  torque: signals.rotor.torque.mean
  draft: signals.hitch.draft.mean
  vertical: signals.hitch.vertical.mean
  burying_rate: metrics.straw_burying_rate
  straw_kept: metrics.straw_in_squares_after_kg
  flatness: metrics.surface_flatness_m
  tillage_depth: metrics.tillage_depth_m
  fertiliser_depth: metrics.fertiliser_depth_mean_m
  sweep: run.max_mesh_sweep
threads: 2
