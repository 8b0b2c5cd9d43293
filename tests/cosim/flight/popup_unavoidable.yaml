# Unavoidable: at 250 m/s (turn radius 3.7 km at 60 deg bank) a 1 km sphere appears
# 2 s before the straight path enters it.
name: popup_unavoidable
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [250, 0, 0]
targets:
  - name: popup
    position_m: [6000, 0, 1000]
    semi_axes_m: [1000, 1000, 1000]
    appear_s: 18
simulation: {step_s: 0.01, duration_s: 40}
