# Bad: machine.urdf names a file that does not exist.
time:
  end: 1 s
machine:
  urdf: no_such_machine.urdf
