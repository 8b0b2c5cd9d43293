# Bad input: a negative velocity sigma on one target.
name: bad
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
    report_errors: {sigma_vel_h_mps: -1.25}
simulation:
  step_s: 0.05
  duration_s: 2
