# Fly to a goal past a crossing target, then on: the UAV must not circle the goal.
name: goal_then_hold
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
  goal_m: [5000, 0, 1000]
targets:
  - name: crosser
    position_m: [2500, -1500, 1000]
    velocity_mps: [0, 40, 0]
    semi_axes_m: [300, 300, 150]
simulation: {step_s: 0.01, duration_s: 150}
