# Bad input: a recorded track whose file is not there.
name: bad
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: recorded
    track: no_such_track.csv
    semi_axes_m: [300, 300, 150]
simulation:
  step_s: 0.05
  duration_s: 2
