# Multi-intruder: four targets converge on the own track from several sides.
name: multi_intruder
description: Head-on, crossing from either side and a descending target, all near 40-60 s.
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
  tau_phi_s: 0.5
  tau_theta_s: 0.5
  bank_limit_deg: 60
  pitch_limit_deg: 30
  goal_m: [10000, 0, 1000]
targets:
  - name: oncoming
    position_m: [7000, 200, 1000]
    velocity_mps: [-40, 0, 0]
    semi_axes_m: [300, 300, 150]
  - name: from_right
    position_m: [3000, -2000, 1000]
    velocity_mps: [0, 40, 0]
    semi_axes_m: [300, 300, 150]
  - name: from_left
    position_m: [3600, 2400, 1050]
    velocity_mps: [0, -40, 0]
    semi_axes_m: [300, 300, 150]
  - name: descender
    position_m: [2400, -100, 2200]
    velocity_mps: [0, 0, -30]
    semi_axes_m: [300, 300, 150]
guidance: {mode: exact, rate_hz: 10, look_ahead_s: 60, margin: 1.1}
simulation: {step_s: 0.01, duration_s: 100}
