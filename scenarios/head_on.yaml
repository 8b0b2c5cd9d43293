# Head-on: a target flies straight at the own UAV, same altitude.
name: head_on
description: Head-on encounter at 1 km altitude, closing speed 100 m/s.
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
  tau_phi_s: 0.5
  tau_theta_s: 0.5
  bank_limit_deg: 60
  pitch_limit_deg: 30
  goal_m: [12000, 0, 1000]
targets:
  - name: oncoming
    position_m: [6000, 0, 1000]
    velocity_mps: [-40, 0, 0]
    semi_axes_m: [300, 300, 150]
guidance: {mode: exact, rate_hz: 10, look_ahead_s: 60, margin: 1.1}
simulation: {step_s: 0.01, duration_s: 100}
