# Bad: the URDF closes a loop with a second parent joint (loop.urdf, joint close_loop).
time:
  end: 1 s
machine:
  urdf: loop.urdf
