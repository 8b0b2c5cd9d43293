# A crossing that slides along the margin surface: at about 80 s the UAV sits a few
# millimetres inside the margin surface (10 m outside the true one).
name: crossing_margin
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [80, 0, 0]
  tau_phi_s: 0.5
  tau_theta_s: 0.5
targets:
  - name: crosser
    position_m: [3005.887, 3394.113, 1000]
    velocity_mps: [42.426, -42.426, 0]
    semi_axes_m: [400, 400, 200]
guidance: {margin: 1.05}
simulation: {step_s: 0.01, duration_s: 120}
