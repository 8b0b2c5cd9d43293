# Bad input: manoeuvre times that do not increase.
name: bad
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: turner
    position_m: [3000, 1500, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
    manoeuvres: [{at_s: 5, turn_rate_dps: 3}, {at_s: 4, turn_rate_dps: 0}]
simulation:
  step_s: 0.05
  duration_s: 2
