# Bad: the URDF it names refers to a mesh file that does not exist.
time:
  end: 1 s
machine:
  urdf: missing_mesh.urdf
