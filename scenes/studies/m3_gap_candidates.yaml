# The 7 % gap of tilth's M3 bending peak (3.00 N at SPEC's rate) to the study's 2.80 N
# (issue 16): each candidate the scene can change, one at a time from SPEC's calibrated
# set, its effect on the peak measured, the nose at 30x (9000 mm/min; 3.05 N there,
# 1.7 % above the full rate's, docs/bonds.md). A candidate that moves the peak by 7 % is
# a cause worth checking against what the original study did; one that does not is ruled
# out. Not here (not scene keys): the supports' and nose's radii (the rig's URDF) and
# the bond law's J/2 (the law itself). Bonding the diagonals too (bed.bonds.max_gap 0.4 mm)
# needs dt <= 4.09e-7 s (their bonds' frequency), so it is a run of its own:
#   tilth run scenes/m3_straw_bending.yaml --set nose_speed=9000mm/min
#     --set bed.bonds.max_gap=0.4mm --set bed.dt=4e-7s --threads 1
# docs/models/m3_straw.md, "The 7 % gap".
#   tilth study scenes/studies/m3_gap_candidates.yaml --jobs 2
tilth_study: 1
name: m3_gap_candidates
scene: ../m3_straw_bending.yaml
design: one_at_a_time
vary:
  # the bond's radius against the spheres': SPEC's 0.48 mm, and the sphere radius
  bed.bonds.radius: [0.48 mm, 0.4 mm]
  # the straw's contact stiffness (at the supports and the nose): SPEC's 1 MPa, halved, doubled
  bed.materials.straw.shear_modulus: [1e6 Pa, 5e5 Pa, 2e6 Pa]
  # the straw-steel friction at the supports and the nose: SPEC's 0.164, none, 0.4
  bed.pairs.straw-steel.friction: [0.164, 0.0, 0.4]
  # and its rolling friction: SPEC's 0.088, none
  bed.pairs.straw-steel.rolling_friction: [0.088, 0.0]
reference: {bed.bonds.radius: 0.48 mm, bed.materials.straw.shear_modulus: 1e6 Pa, bed.pairs.straw-steel.friction: 0.164,
            bed.pairs.straw-steel.rolling_friction: 0.088}
responses:
  peak: signals.nose.soil_fz.max
  peak_at: signals.nose.soil_fz.max_at_s
set: {nose_speed: 9000 mm/min}
threads: 1
