# The paper's two-target encounter (section 6.2), with target 2 at the corrected
# position (0, 1.5, -6.0) km (see docs/method.md: the printed (0, 15, -60) km
# never meets the straight path).
name: two_targets
description: >
  ICAS 2012 section 6, two targets. The straight path enters target 1 at 95.6 s and
  target 2 (large, stationary) at 104.0 s.
ownship:
  position_m: [10000, 20000, 7000]
  velocity_mps: [-70, -130, -115]
  tau_phi_s: 0.5
  tau_theta_s: 0.5
  bank_limit_deg: 60
  pitch_limit_deg: 45
targets:
  - name: target1
    position_m: [0, 0, 0]
    velocity_mps: [30, 70, -50]
    semi_axes_m: [2000, 1500, 1000]
  - name: target2
    position_m: [0, 1500, -6000]
    velocity_mps: [0, 0, 0]
    semi_axes_m: [5000, 6500, 3000]
guidance:
  mode: exact
  rate_hz: 10
  look_ahead_s: 120
  margin: 1.05
simulation:
  step_s: 0.01
  duration_s: 200
seed: 0
