# Bad: a moving link of the URDF has no mass.
time:
  end: 1 s
machine:
  urdf: massless.urdf
