# The paper's pairwise encounter flown by a third-party plant FMU through a port map.
# Build the FMU first (pythonfmu, offline):
#   pythonfmu build -f tests/models/ned_aircraft.py -d scenarios/byo
name: pairwise_ned
description: >
  scenarios/pairwise.yaml with the own UAV flown by NedAircraft.fmu (NED, feet, degrees,
  knots) through ned_aircraft.map.yaml; the targets come from the built-in plant.
plant:
  fmu: NedAircraft.fmu
  map: ned_aircraft.map.yaml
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
