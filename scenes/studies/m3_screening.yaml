# Screening SPEC M3's bond and contact parameters for the bending peak (issue 16,
# calibration step 1): a Plackett-Burman design of the six factors over SPEC's ranges, the
# nose at 30x (9000 mm/min: its peak is 1.7 % above the full rate's, docs/bonds.md), and one
# centre run. The analysis says which factors move the peak; a response surface on those
# follows (issue 16).
#   tilth study scenes/studies/m3_screening.yaml --jobs 2
tilth_study: 1
name: m3_screening
scene: ../m3_straw_bending.yaml
design: {type: plackett_burman, centre: 1}
vary:
  bed.pairs.straw-straw.restitution: [0.1, 0.5]
  bed.pairs.straw-steel.restitution: [0.1, 0.5]
  bed.bonds.normal_stiffness: [1e10 N/m^3, 4e10 N/m^3]
  bed.bonds.shear_stiffness: [1e10 N/m^3, 4e10 N/m^3]
  bed.bonds.normal_strength: [1e8 Pa, 1e9 Pa]
  bed.bonds.shear_strength: [1e8 Pa, 1e9 Pa]
responses:
  peak: signals.nose.soil_fz.max
  peak_at: signals.nose.soil_fz.max_at_s
analysis: {response: peak, target: 2.75}
set: {nose_speed: 9000 mm/min}
threads: 1
