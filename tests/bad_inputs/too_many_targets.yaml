# Bad input: 17 targets: the plant has 16 slots.
name: bad
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
  - {position_m: [3000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [4000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [5000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [6000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [7000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [8000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [9000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [10000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [11000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [12000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [13000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [14000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [15000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [16000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [17000, 5000, 1000], semi_axes_m: [300, 300, 150]}
  - {position_m: [18000, 5000, 1000], semi_axes_m: [300, 300, 150]}
simulation:
  step_s: 0.05
  duration_s: 2
