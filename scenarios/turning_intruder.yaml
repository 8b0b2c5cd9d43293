# Turning intruder: a target that first passes wide of the own track, then turns towards
# it. The plant flies the turn (targets[].manoeuvres); guidance sees the new velocity in
# each report and re-plans.
name: turning_intruder
description: An oncoming target 1.5 km to the side turns 45 deg towards the own track at 10 s.
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
  tau_phi_s: 0.5
  tau_theta_s: 0.5
  bank_limit_deg: 60
  pitch_limit_deg: 30
  goal_m: [9000, 0, 1000]
targets:
  - name: turner
    position_m: [5500, 1500, 1000]
    velocity_mps: [-45, 0, 0]
    semi_axes_m: [300, 300, 150]
    # from 10 s a 3 deg/s turn to the left (towards the own track), level again at 25 s
    manoeuvres: [{at_s: 10, turn_rate_dps: 3}, {at_s: 25, turn_rate_dps: 0}]
guidance: {mode: exact, rate_hz: 10, look_ahead_s: 60, margin: 1.1}
simulation: {step_s: 0.01, duration_s: 100}
