# Bad: the URDF (in this folder) names a mesh in a package:// that cannot be found.
time:
  end: 1 s
machine:
  urdf: package_missing.urdf
