# Head-on with a 1 Hz data link and 0.5 s latency: every report moves the plan.
name: headon_link_1hz
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [120, 0, 0]
targets:
  - name: oncoming
    position_m: [14700, 100, 1000]
    velocity_mps: [-90, 0, 0]
    semi_axes_m: [300, 300, 300]
datalink: {rate_hz: 1, latency_s: 0.5}
simulation: {step_s: 0.01, duration_s: 90}
