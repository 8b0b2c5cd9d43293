# Turning region: the turning intruder of turning_intruder.yaml with a region long along
# its track (orientation: velocity). The region turns with the target: first lying across
# the own track's far side, then swinging round towards it as the target turns.
name: turning_region
description: An oncoming target turns 45 deg towards the own track; its elongated region turns with it.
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
    semi_axes_m: [900, 250, 150]  # along track, across track, up
    orientation: velocity
    # from 10 s a 3 deg/s turn to the left (towards the own track), level again at 25 s
    manoeuvres: [{at_s: 10, turn_rate_dps: 3}, {at_s: 25, turn_rate_dps: 0}]
guidance: {mode: exact, rate_hz: 10, look_ahead_s: 60, margin: 1.1}
simulation: {step_s: 0.01, duration_s: 100}
