# SPEC M2's three blades: the inputs of SPEC's general rule for a blade's side edge, the
# Archimedes spiral rho = rho_a + c theta with
#   rho_a = sqrt(R^2 + S^2 - 2 S sqrt(2 R b - b^2))   (R radius, S pitch, b depth)
#   c     = rho_b / tan(tau_n)                        (rho_b = R, tau_n the sliding angle)
# (tools/meshgen/m2_rotor.h, docs/models/m2_rotor.md "The blades"). The committed
# models/m2_rotor and meshes/m2_rotor are generated from this file:
#   tilth_meshgen --m2-blades tools/meshgen/m2_blades.yaml --out .
# A rule with no solution (a depth that buries the 150 mm tube, a pitch longer than the
# cut's chord, a sliding angle outside 0-90 deg) is refused at its key, exit 2.
deep:       # SPEC: R 245 mm, S 25.4 mm, rho = 221.8 + 171.6 theta mm, 45 mm working width
  radius: 245 mm
  pitch: 25.4 mm
  depth: 150 mm             # SPEC M2's tillage depth (it places the soil surface, too)
  sliding_angle: 55 deg
  working_width: 45 mm
shallow:    # SPEC: R 210 mm, S 50.8 mm, rho = 166.4 + 147.1 theta mm, 65 mm working width
  radius: 210 mm
  pitch: 50.8 mm
  depth: 114.3 mm           # not in SPEC: the depth its published rho_a = 166.4 mm needs
  sliding_angle: 55 deg
  working_width: 65 mm
straight:   # SPEC: radius 310 mm, spiral 130 -> 310 mm (given by its radii, not by S and b)
  radius: 310 mm
  spiral_start: 130 mm
  sliding_angle: 55 deg
