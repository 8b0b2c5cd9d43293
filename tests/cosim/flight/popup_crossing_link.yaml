# A resolvable pop-up crossing reported over a 1 Hz link with 1.5 s latency: reports
# are up to 2.5 s old, and the target moves 125 m in that time against a margin gap of
# 15 m. With dead-reckoning (the default) it clears; without, it intrudes.
name: popup_crossing_link
ownship: {position_m: [0, 0, 1000], velocity_mps: [100, 0, 0]}
targets:
  - name: crosser
    position_m: [3000, 1500, 1000]
    velocity_mps: [0, -50, 0]
    semi_axes_m: [300, 300, 150]
    appear_s: 20
datalink: {rate_hz: 1, latency_s: 1.5}
simulation: {step_s: 0.01, duration_s: 50}
