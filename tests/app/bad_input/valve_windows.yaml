# Bad input: machine.valves (the M1 bottom valves' encoder windows on a wheel's joint);
# the cases set one window wrong (a gap, an overlap) or a nozzle behind a valve not there.
tilth: 1
time: {end: 0.1 s, mbd_dt: 1 ms}
machine:
  urdf: ../../../models/rigs/wheel.urdf
  drives: {wheel: {joint: wheel, speed: 180 rpm}}
  valves:
    bottom:
      encoder: {joint: wheel, counts: 2000}
      windows:
        valve_1: {from: 0, to: 667}
        valve_2: {from: 667, to: 1334}
        valve_3: {from: 1334, to: 2000}
