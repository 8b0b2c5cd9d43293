# Overtaking: the own UAV catches up with a slower target on the same track.
name: overtaking
description: Own 60 m/s overtakes a 30 m/s target 1.5 km ahead.
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
  tau_phi_s: 0.5
  tau_theta_s: 0.5
  bank_limit_deg: 60
  pitch_limit_deg: 30
  goal_m: [8000, 0, 1000]
targets:
  - name: slower
    position_m: [1500, 0, 1000]
    velocity_mps: [30, 0, 0]
    semi_axes_m: [300, 300, 150]
guidance: {mode: exact, rate_hz: 10, look_ahead_s: 60, margin: 1.1}
simulation: {step_s: 0.01, duration_s: 100}
