# The paper's pairwise encounter (section 6.1): the own UAV and target 1.
# Paper units are km; here everything is SI (m, m/s, s) with units in the key names.
name: pairwise
description: >
  ICAS 2012 section 6, pairwise case. The straight path enters target 1's ellipsoid at
  95.6 s; the UAV must graze it without intrusion.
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
guidance:
  mode: exact
  rate_hz: 10
  look_ahead_s: 120
  margin: 1.05
simulation:
  step_s: 0.01
  duration_s: 150
seed: 0
