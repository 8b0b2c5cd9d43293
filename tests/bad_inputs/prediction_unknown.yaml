# Bad input: a target prediction that does not exist.
name: bad
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation:
  step_s: 0.05
  duration_s: 2
guidance:
  prediction: circular
