deep:
  radius: 245 mm
  pitch: 25.4 mm
  depth: 300 mm
  sliding_angle: 55 deg
  working_width: 45 mm
shallow:
  radius: 210 mm
  pitch: 50.8 mm
  depth: 114.3 mm
  sliding_angle: 55 deg
  working_width: 65 mm
straight:
  radius: 310 mm
  spiral_start: 130 mm
  sliding_angle: 55 deg
