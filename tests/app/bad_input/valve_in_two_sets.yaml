# Bad input: a valve name in two sets of machine.valves (a nozzle names its valve alone).
tilth: 1
time: {end: 0.1 s, mbd_dt: 1 ms}
machine:
  urdf: ../../../models/rigs/wheel.urdf
  drives: {wheel: {joint: wheel, speed: 180 rpm}}
  valves:
    bottom:
      encoder: {joint: wheel, counts: 4}
      windows: {left: {from: 0, to: 2}, right: {from: 2, to: 4}}
    top:
      encoder: {joint: wheel, counts: 4}
      windows: {left: {from: 1, to: 3}, middle: {from: 3, to: 1}}
