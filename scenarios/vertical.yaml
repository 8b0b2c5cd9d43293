# Vertical: a descending target passes through the own UAV's altitude ahead of it.
name: vertical
description: Target descends at 30 m/s through the own altitude at the own position at 50 s.
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
  tau_phi_s: 0.5
  tau_theta_s: 0.5
  bank_limit_deg: 60
  pitch_limit_deg: 30
  goal_m: [9000, 0, 1000]
targets:
  - name: descender
    position_m: [3000, 0, 2500]
    velocity_mps: [0, 0, -30]
    semi_axes_m: [300, 300, 150]
guidance: {mode: exact, rate_hz: 10, look_ahead_s: 60, margin: 1.1}
simulation: {step_s: 0.01, duration_s: 100}
