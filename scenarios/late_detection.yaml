# Late detection: the pairwise geometry, but target 1 is only known from 80 s on
# (as if it came into sensor range late) and reports arrive at 1 Hz, 0.5 s late.
# Detection 15 s before entry leaves little room: actuator lag and timing show here.
name: late_detection
description: Pairwise geometry with a late, slow, delayed data link.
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
    appear_s: 80
guidance: {mode: exact, rate_hz: 10, look_ahead_s: 120, margin: 1.05}
datalink: {rate_hz: 1, latency_s: 0.5, extrapolate: false}
simulation: {step_s: 0.01, duration_s: 150}
