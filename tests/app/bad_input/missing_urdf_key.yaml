# Bad: machine.urdf (required) is missing.
time:
  end: 1 s
machine:
  position: [0, 0, 0.6 m]
