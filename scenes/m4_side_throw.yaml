# SPEC M4 whole: the side-throwing cotton-stalk device (models/m4_side_throw: the double-flight
# screw conveyor in its trough, the outlet and its duct, the throwing wheel with `blades` rubber
# blades) pulled at 2.2 m/s over the soil plate; SPEC's three stalk factories stand for the
# crushing rotor's output (the rotor is left out: nothing of it but its throw reaches the
# conveyor). At the end: SPEC's throwing width and uniformity of the landed stalk (issue 13;
# docs/models/m4_side_throw.md has the assumptions, the study and the costs).
#   tilth check scenes/m4_side_throw.yaml   (what it will cost, before starting)
#   tilth run scenes/m4_side_throw.yaml
# The study: tilth study scenes/studies/m4_wheel_speed.yaml (and m4_blades.yaml).
#
# Cost (docs/models/m4_side_throw.md, "Cost"): run H5, this scene as committed, completes in
# 41 min 40 s on the 2-core VM (--threads 2; width 1.55 m, uniformity 0.507); seed 2 in
# 41 min 19 s on 1 thread (1.65 m, 0.693). NOT EVERY SEED COMPLETES: seed 3 stopped at
# 2.53 s with two stalk spheres squeezed half their radii into each other in the trough's
# clearance just past the third factory (exit 3; its partial metrics are kept). Stalk
# whipped by the flights went up to 42 m/s at the logged rows (bed.max_speed below). What
# the scene gives up, and what each choice is known to cost:
#   - the stalk's shear modulus is SPEC's / 10 (69 MPa; the step 3.2x longer); SPEC / 100
#     stopped at once with stalk 0.9 of a radius into the screw's 13 m/s flight tips; the
#     plate's soil gets the same modulus (SPEC's 1 MPa let landing stalk sink too deep);
#     not measured against SPEC's modulus (about 2 hours a run at 0.1 T_R);
#   - dt 0.1 T_R, not 0.2: at 0.2 rods whipped by the flights reached the engine's 76 m/s
#     blow-up bound at 2.62 s (G), at 0.1 at 4.53 s (H3); the bound is now bed.max_speed;
#   - landed stalk at rest leaves the bed, its mass and place kept (metrics.throwing.remove);
#     `--set metrics.throwing.remove=false` keeps it there, the check of that choice (not
#     run yet);
#   - only the travel the metrics need: 5.1 s (11.2 m of the plate's 20 m), the 5 m stretch
#     from 5.5 m on, chosen from run H2's outflow, steady from 2.25 s (the wheel at 5.45 m).
#     H5 did not bear it out: its trough filled from 3.2 s (1.35 to 2.37 kg by 5.0 s), the
#     outflow fell from about 2 to 1.3-1.8 kg/s, and the stretch's last two metres got 0.45
#     and 0.21 kg against 0.70 to 0.95 (less thrown, and not all landed by the end);
#   - the wheel alone (--set duct_share=1, the studies' choice): a fifth of the cost, but
#     its centred stream throws 21 % of the stalk left of the wheel's axis where the whole
#     machine throws 50 % (W2, W3 against H2): not yet a stand-in for the machine.
tilth: 1
name: m4_side_throw

params:
  wheel_speed: 400 rpm        # SPEC M4 (300-500)
  blades: 4                   # SPEC M4 (2-4)
  conveyor_speed: 800 rpm     # SPEC M4 (800-1200)
  forward_speed: 2.2 m/s      # SPEC M4
  seed: 1                     # the stalk streams' random seeds (repeats)
  # SPEC's feed: 4.5 t/ha of stalk over 2.1 m at the forward speed is
  # 0.45 kg/m^2 x 2.1 m x 2.2 m/s = 2.079 kg/s.
  feed_rate: 0.45 kg/m^2 * 2.1 m * $forward_speed
  # The share of the feed made in the duct over the wheel instead of by the factories: 0 is
  # the whole machine; 1 the wheel alone, fed at the feed rate (a conveyor that carries its
  # feed passes it on), the trade "model only the wheel" (docs/models/m4_side_throw.md).
  duct_share: 0
  factory_rate: $feed_rate * (1 - $duct_share) / 3    # a third each
  stalk_modulus: 6.9e7 Pa     # SPEC M4's 0.69 GPa / 10 (see above)
  # The frame's origin is the conveyor axis at the middle of the working width, 650 mm up.
  machine_y: 1.05 m
  wheel_y: $machine_y + 1.19 m    # the wheel's axis (models/m4_side_throw/m4_side_throw.urdf)

param_limits:
  blades: {min: 2, max: 4}    # SPEC M4: 2-4 rubber blades
  duct_share: {min: 0, max: 1}
  wheel_speed: {above: 0 rpm} # a wheel that does not turn throws nothing

time:
  # Stalk lands from about 1 m behind the wheel to 0.6 m ahead of it (runs W2, H2): the
  # stretch 5.5 to 10.5 m is thrown while the wheel goes from about 4.9 to 11.5 m, after the
  # outflow is steady (2.25 s, 5.45 m); the wheel is at 11.5 m at 5.0 s.
  end: 5.1 s
  coupling: 1

bed:
  # 0.1 T_R: at 0.2 a jam of stalk against the flights stopped the run at 2.62 s (run G).
  dt: 0.1 rayleigh
  # The engine's blow-up detector stops a run at 76 m/s here. Rigid rods squeezed between
  # the flights and the trough (in its 16 mm clearance) and against each other are flung
  # faster than the flights' 13 m/s: run H3 stopped at 4.53 s on two rods pressed together
  # 8 to 12 % of the radii deep, each turning about an end in the clearance, one end at
  # 76 m/s, driven up from 4 m/s over 2.5 ms by hits (one at about 9 m/s) and the squeeze,
  # smoothly over hundreds of steps. Read as a lever of the rigid-rod model, not an unstable
  # step: halving dt (run G against H3) moved it, did not end it; a real stalk crushes
  # there. The run goes on past such whips; log.csv's bed.max_speed shows them
  # (docs/models/m4_side_throw.md).
  max_speed: 250 m/s
  materials:
    # SPEC M4 gives no stalk density: 600 kg/m^3 assumed (green cotton stalk); the spheres'
    # density is set so that a 12-sphere clump weighs what the 7 x 126 mm cylinder of
    # 600 kg/m^3 does (2.91 g): 600 x 4.849e-6 / (12 x 1.796e-7) = 1350 kg/m^3.
    stalk: {density: 1350 kg/m^3, shear_modulus: $stalk_modulus, poisson: 0.35}
    steel: {density: 7850 kg/m^3, shear_modulus: 79.4e9 Pa, poisson: 0.30}    # SPEC M4 (45#)
    # SPEC M4's soil (1 MPa, a DEM soil particle's reduced modulus) as the plate's wall let
    # a stalk landing at 2.7 m/s sink half its radius into it and stopped the run (t = 1.27
    # s); the plate gets the stalk's modulus (the landing's restitution and friction stay
    # SPEC's pair's): its stiffness only sets how deep and how long a landing contact is.
    soil: {density: 1800 kg/m^3, shear_modulus: $stalk_modulus, poisson: 0.25}
    # Assumed, and stiffened: the blades get the stalk's own (reduced) modulus. With a casing
    # about the wheel, blades of a hard rubber's 2 MPa and of 10 MPa let stalk sheared at its
    # lip 0.9 of a sphere's radius deep and the run refused; the casing is gone since, and
    # a softer blade is not yet retried (docs/models/m4_side_throw.md).
    rubber: {density: 1200 kg/m^3, shear_modulus: $stalk_modulus, poisson: 0.45}
  pairs:
    # SPEC M4; the stalk-stalk and stalk-soil frictions it does not give are SPEC M1's
    # straw-straw and straw-soil ones (0.64, 0.37; 0.50, 0.29), the nearest measured pairs.
    # Why not a stalk's 0.05 of rolling on steel: a stalk rolls on soil 10 m and more at
    # 0.05 before it rests (docs/models/m4_side_throw.md).
    stalk-stalk: {restitution: 0.45, friction: 0.64, rolling_friction: 0.37}
    stalk-steel: {restitution: 0.50, friction: 0.45, rolling_friction: 0.05}
    stalk-soil: {restitution: 0.2, friction: 0.50, rolling_friction: 0.29}
    stalk-rubber: {restitution: 0.3, friction: 0.5, rolling_friction: 0.05}
  bin:
    # The field plate: a soil floor, open sides (stalk thrown past them leaves, counted);
    # x: the 9.2 m of travel run; y: the plate under the machine and 0.6 m beyond each side.
    origin: [0, -0.6 m, 0]
    size: [12 m, 3.4 m, 1.2 m]
    material: soil
    walls: floor
  templates:
    stalk: {material: stalk, spheres: 12, radius: 3.5 mm, length: 126 mm}   # SPEC M4
  drag:
    materials: {stalk: {coefficient: 0.36}}   # SPEC M4's C_a
  sources:
    # SPEC M4: three 300 x 100 x 100 mm factories evenly across the width, on the rotor
    # housing's tangent behind its top, moving with the machine; the stalk leaves along the
    # tangent, back and down into the trough, at 5 m/s (assumed: SPEC gives no speed).
    factory_1:
      link: frame
      template: stalk
      place: centres          # SPEC's factory is shallower than the stalk is long
      region: {lo: [0.22 m, -0.85 m, 0.18 m], hi: [0.32 m, -0.55 m, 0.28 m]}
      velocity: [-4.33 m/s, 0, -2.5 m/s]
      mass_rate: $factory_rate
      seed: $seed * 3 + 1
    factory_2:
      link: frame
      template: stalk
      place: centres          # SPEC's factory is shallower than the stalk is long
      region: {lo: [0.22 m, -0.15 m, 0.18 m], hi: [0.32 m, 0.15 m, 0.28 m]}
      velocity: [-4.33 m/s, 0, -2.5 m/s]
      mass_rate: $factory_rate
      seed: $seed * 3 + 2
    factory_3:
      link: frame
      template: stalk
      place: centres          # SPEC's factory is shallower than the stalk is long
      region: {lo: [0.22 m, 0.55 m, 0.18 m], hi: [0.32 m, 0.85 m, 0.28 m]}
      velocity: [-4.33 m/s, 0, -2.5 m/s]
      mass_rate: $factory_rate
      seed: $seed * 3 + 3
    # Off unless duct_share > 0: stalk made in the duct under the outlet, centred over the
    # disc, moving down at 1.5 m/s (assumed; the conveyor's own stalk falls 71 mm to the +y
    # side of the disc's axis at 1.85 m/s, measured in run H2: the next step).
    duct:
      link: frame
      template: stalk
      place: centres
      region: {lo: [-0.05 m, 1.12 m, -0.20 m], hi: [0.05 m, 1.26 m, 0 m]}
      velocity: [0, 0, -1.5 m/s]
      mass_rate: $feed_rate * $duct_share
      seed: $seed * 3 + 4

machine:
  urdf: ../models/m4_side_throw/m4_side_throw.urdf
  position: [0.5 m, $machine_y, 0.65 m]
  patterns:
    blades: {link: blade, count: $blades}
  drives:
    conveyor: {joint: conveyor, speed: $conveyor_speed, max_torque: 3000 N*m}
    wheel: {joint: wheel, speed: $wheel_speed, max_torque: 1000 N*m}
  contacts:
    frame: {material: steel}
    screw: {material: steel}
    wheel: {material: steel}
    blade: {material: rubber}
  hitch:
    speed: $forward_speed
    vertical: held

metrics:
  # SPEC M4: 82 bins of 25 mm from the wheel's axis to the right of travel, over 5 m of
  # travel; 5 bins of 1000 mm along it for the uniformity.
  throwing:
    material: stalk
    origin_y: $wheel_y
    direction: -y
    along_from: 5.5 m
    rest_speed: 0.05 m/s
    height: 30 mm

output:
  log_every: 10 ms
  # The machine's hold-up, in the frame's coordinates: the trough with its housing over the
  # feed length, and the outlet with its duct. What the factories made less these two is
  # what has left the machine (docs/models/m4_side_throw.md, "Conveyor throughput").
  regions:
    trough: {box: {lo: [-0.18 m, -1.06 m, -0.18 m], hi: [0.43 m, 1.05 m, 0.41 m]}, link: frame}
    outlet: {box: {lo: [-0.18 m, 1.05 m, -0.30 m], hi: [0.43 m, 1.34 m, 0.41 m]}, link: frame}
  stats_from: 2.25 s          # the outflow steady (docs/models/m4_side_throw.md)
  frames:
    every: 0.25 s
    width: 1280
    height: 720
    camera: iso
    color: speed
