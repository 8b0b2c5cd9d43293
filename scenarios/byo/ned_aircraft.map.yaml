# Port map of tests/models/ned_aircraft.py (NedAircraft, exported with pythonfmu):
# NED axes, heading from north clockwise, feet, degrees, knots, vertical speed in ft/min.
# Check it with:  cosim check-fmu NedAircraft.fmu --map scenarios/byo/ned_aircraft.map.yaml
frame: NED                  # x north, y east, z down; heading from north, clockwise
ownship:
  bank_cmd:  {var: bank_cmd_deg, unit: deg}
  pitch_cmd: {var: pitch_cmd_deg, unit: deg}
  position:  {vars: [pos_north_ft, pos_east_ft, pos_down_ft], unit: ft}
  velocity:  {vars: [vel_north_kt, vel_east_kt, vel_down_fpm], unit: [kt, kt, ft/min]}
  heading:   {var: heading_deg, unit: deg}
  bank:      {var: bank_deg, unit: deg}
  pitch:     {var: pitch_deg, unit: deg}
initial:                    # the scenario's start state is written to these parameters
  position:    {vars: [north0_ft, east0_ft, down0_ft], unit: ft}
  heading:     {var: heading0_deg, unit: deg}
  flight_path: {var: gamma0_deg, unit: deg}
  speed:       {var: airspeed_kt, unit: kt}
  bank:        {var: bank0_deg, unit: deg}
dynamics:                   # the scenario's lags and RK4 sub-step
  tau_bank:    {var: tau_bank, unit: s}
  tau_pitch:   {var: tau_pitch, unit: s}
  max_substep: {var: dt_max_s, unit: s}
parameters:                 # fixed values, set before initialisation
  mass_kg: 25.0
  gear_down: false
targets: builtin            # the built-in plant, own UAV disabled, carries the targets
