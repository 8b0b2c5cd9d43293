# Crossing: a target from the right crosses the own track at right angles.
name: crossing
description: 90-degree crossing; both would reach the crossing point at 50 s.
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
  tau_phi_s: 0.5
  tau_theta_s: 0.5
  bank_limit_deg: 60
  pitch_limit_deg: 30
  goal_m: [9000, 0, 1000]
targets:
  - name: crosser
    position_m: [3000, -2500, 1000]
    velocity_mps: [0, 50, 0]
    semi_axes_m: [300, 300, 150]
guidance: {mode: exact, rate_hz: 10, look_ahead_s: 60, margin: 1.1}
simulation: {step_s: 0.01, duration_s: 100}
