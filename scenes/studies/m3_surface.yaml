# The response surface of SPEC M3's bending peak in the two factors that the screening
# (scenes/studies/m3_screening.yaml) found significant, the bonds' normal and shear
# stiffness, over SPEC's range 1e10-4e10 N/m^3 (face-centred, so every run stays inside it);
# the rest at the scene's calibrated set. Nose at 30x. The analysis finds the setting for
# the measured 2.75 N and runs it as a confirmation run (issue 16, calibration step 2).
#   tilth study scenes/studies/m3_surface.yaml --jobs 2
tilth_study: 1
name: m3_surface
scene: ../m3_straw_bending.yaml
design: {type: central_composite, axial: face_centred, centre: 1}
vary:
  bed.bonds.normal_stiffness: [1e10 N/m^3, 4e10 N/m^3]
  bed.bonds.shear_stiffness: [1e10 N/m^3, 4e10 N/m^3]
responses:
  peak: signals.nose.soil_fz.max
  peak_at: signals.nose.soil_fz.max_at_s
analysis: {response: peak, target: 2.75}
set: {nose_speed: 9000 mm/min}
threads: 1
