# Bad: the URDF it names is not well-formed XML.
time:
  end: 1 s
machine:
  urdf: malformed.urdf
