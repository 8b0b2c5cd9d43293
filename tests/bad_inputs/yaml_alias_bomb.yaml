# Bad input: nine levels of anchors and aliases (a 'billion laughs' alias bomb) under description.
name: bomb
description: &i9 [&i8 [&i7 [&i6 [&i5 [&i4 [&i3 [&i2 [&i1 [x, x, x, x, x, x, x, x, x, x], *i1, *i1, *i1, *i1, *i1, *i1, *i1, *i1, *i1], *i2, *i2, *i2, *i2, *i2, *i2, *i2, *i2, *i2], *i3, *i3, *i3, *i3, *i3, *i3, *i3, *i3, *i3], *i4, *i4, *i4, *i4, *i4, *i4, *i4, *i4, *i4], *i5, *i5, *i5, *i5, *i5, *i5, *i5, *i5, *i5], *i6, *i6, *i6, *i6, *i6, *i6, *i6, *i6, *i6], *i7, *i7, *i7, *i7, *i7, *i7, *i7, *i7, *i7], *i8, *i8, *i8, *i8, *i8, *i8, *i8, *i8, *i8]
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation:
  step_s: 0.05
  duration_s: 2
