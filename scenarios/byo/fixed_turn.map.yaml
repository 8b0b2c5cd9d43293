# Controller map of FixedTurnController.fmu (tests/models/fixed_turn_controller.py, a
# pythonfmu controller that ignores the targets and flies a fixed turn), in its own NED
# axes, feet and degrees. Build it with
#   pythonfmu build -f tests/models/fixed_turn_controller.py -d scenarios/byo
# and fly it with `controller: {fmu: FixedTurnController.fmu, map: fixed_turn.map.yaml}`.
kind: controller
frame: NED                  # x north, y east, z down; heading from north, clockwise
ownship:                    # what the master writes every step (controller inputs)
  position: {vars: [pos_n_ft, pos_e_ft, pos_d_ft], unit: ft}
  heading:  {var: hdg_deg, unit: deg}
  pitch:    {var: gamma_deg, unit: deg}
commands:                   # what the master reads every step (controller outputs)
  bank_cmd:  {var: bank_cmd_deg, unit: deg}
  pitch_cmd: {var: pitch_cmd_deg, unit: deg}
guidance:                   # logged on /guidance at guidance.rate_hz
  status: mode_code
  direction: {vars: [dir_n, dir_e, dir_d]}
status_codes: {0: clear, 1: avoiding}   # its codes: 0 straight, 1 turning
parameters:                 # fixed values, set before initialisation
  bank_deg: 20.0
  turn_at_s: 5.0
# no 'targets': this controller takes no target reports
