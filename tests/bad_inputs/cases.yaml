# The bad-input corpus: each entry is one bad input and what `cosim` must answer.
#
# id      the case (also the name of its scenario file, when it has one)
# what    what is wrong
# file    the scenario file in this folder; it is copied into a fresh folder first
# args    the command line after `cosim` (default: run {file} --log-dir {logs});
#         {file} is the copied file, {tmp} its folder, {logs} a log folder that already
#         holds one earlier log (which must come out untouched), {values} the numbers
#         1,2,...,1000 (a long --vary list)
# make    files to create in {tmp} first, name: kind (tests/reliability/test_bad_inputs.py,
#         MAKERS): broken FMUs, folders, other encodings, gains files
# expect  fragments that must all appear in the error message
#
# Every case must exit with code 2, print one `cosim: error:` message and no traceback.
- id: yaml_unclosed_list
  what: a flow list that is never closed
  file: yaml_unclosed_list.yaml
  expect:
  - yaml_unclosed_list.yaml
  - line 6
  - line 5
  - YAML syntax error
  - flow sequence
- id: yaml_bad_indent
  what: a key indented deeper than its siblings
  file: yaml_bad_indent.yaml
  expect:
  - yaml_bad_indent.yaml
  - line 5
  - YAML syntax error
- id: yaml_tab_indent
  what: a tab used for indentation
  file: yaml_tab_indent.yaml
  expect:
  - yaml_tab_indent.yaml
  - line 13
  - YAML syntax error
- id: yaml_unterminated_string
  what: a quoted string that never ends
  file: yaml_unterminated_string.yaml
  expect:
  - yaml_unterminated_string.yaml
  - line
  - YAML syntax error
- id: yaml_duplicate_key
  what: the same key twice in one mapping (YAML would silently keep the last)
  file: yaml_duplicate_key.yaml
  expect:
  - yaml_duplicate_key.yaml
  - line 14
  - simulation.duration_s
  - duplicate key
  - line 13
- id: yaml_top_level_list
  what: a list where the scenario mapping should be
  file: yaml_top_level_list.yaml
  expect:
  - yaml_top_level_list.yaml
  - must be a YAML mapping
  - list
- id: yaml_empty
  what: an empty file
  file: yaml_empty.yaml
  expect:
  - yaml_empty.yaml
  - empty
- id: yaml_alias_loop
  what: an alias to an anchor that is not defined
  file: yaml_alias_loop.yaml
  expect:
  - yaml_alias_loop.yaml
  - line 4
  - YAML syntax error
  - undefined alias
- id: unknown_section
  what: a misspelt section
  file: unknown_section.yaml
  expect:
  - unknown_section.yaml
  - simulaton (line 11)
  - did you mean 'simulation'
- id: unknown_own_key
  what: a misspelt ownship key
  file: unknown_own_key.yaml
  expect:
  - unknown_own_key.yaml
  - ownship.positon_m (line 4)
  - did you mean 'position_m'
- id: unknown_target_key
  what: semi_axis_m instead of semi_axes_m
  file: unknown_target_key.yaml
  expect:
  - unknown_target_key.yaml
  - targets[0].semi_axis_m (line 10)
  - did you mean 'semi_axes_m'
- id: unknown_guidance_key
  what: rate without its unit
  file: unknown_guidance_key.yaml
  expect:
  - unknown_guidance_key.yaml
  - guidance.rate (line 15)
  - did you mean 'rate_hz'
- id: unknown_step_key
  what: step without its unit
  file: unknown_step_key.yaml
  expect:
  - unknown_step_key.yaml
  - simulation.step (line 12)
  - did you mean 'step_s'
- id: wrong_unit_in_key_knots
  what: 'speed in knots: the format wants m/s in velocity_mps'
  file: wrong_unit_in_key_knots.yaml
  expect:
  - wrong_unit_in_key_knots.yaml
  - ownship.velocity_kts (line 5)
  - did you mean 'velocity_mps'
- id: wrong_unit_in_key_rad
  what: 'bank limit in radians: the format wants degrees'
  file: wrong_unit_in_key_rad.yaml
  expect:
  - wrong_unit_in_key_rad.yaml
  - ownship.bank_limit_rad (line 6)
  - did you mean 'bank_limit_deg'
- id: type_duration_word
  what: a word for a number
  file: type_duration_word.yaml
  expect:
  - type_duration_word.yaml
  - simulation.duration_s (line 13)
  - valid number
  - '''ten'''
- id: type_unit_in_value
  what: the unit written into the value
  file: type_unit_in_value.yaml
  expect:
  - type_unit_in_value.yaml
  - simulation.step_s (line 12)
  - valid number
  - '''50 ms'''
- id: type_two_coordinates
  what: a position with two coordinates
  file: type_two_coordinates.yaml
  expect:
  - type_two_coordinates.yaml
  - ownship.position_m (line 4)
  - at least 3 items
- id: type_scalar_position
  what: a scalar where a vector belongs
  file: type_scalar_position.yaml
  expect:
  - type_scalar_position.yaml
  - ownship.position_m (line 4)
  - valid list
- id: type_targets_mapping
  what: targets as a mapping instead of a list
  file: type_targets_mapping.yaml
  expect:
  - type_targets_mapping.yaml
  - targets (line 6)
  - valid list
- id: type_guidance_mode
  what: a guidance mode that does not exist
  file: type_guidance_mode.yaml
  expect:
  - type_guidance_mode.yaml
  - guidance.mode (line 14)
  - '''exact'', ''paper'', ''bands'' or ''off'''
  - '''fast'''
- id: type_semi_axis_word
  what: a word inside the semi-axes
  file: type_semi_axis_word.yaml
  expect:
  - type_semi_axis_word.yaml
  - targets[0].semi_axes_m[1] (line 10)
  - valid number
  - '''big'''
- id: type_fmi_version
  what: FMI 1.0 is not supported
  file: type_fmi_version.yaml
  expect:
  - type_fmi_version.yaml
  - plant.fmi_version (line 14)
  - 2 or 3
  - got 1
- id: type_seed_negative
  what: a negative seed
  file: type_seed_negative.yaml
  expect:
  - type_seed_negative.yaml
  - seed (line 14)
  - greater than or equal to 0
- id: type_seed_fraction
  what: a seed with a fraction
  file: type_seed_fraction.yaml
  expect:
  - type_seed_fraction.yaml
  - seed (line 14)
  - valid integer
- id: type_ownship_string
  what: a section given as a string
  file: type_ownship_string.yaml
  expect:
  - type_ownship_string.yaml
  - ownship (line 3)
  - valid dictionary
- id: type_bank_limit_range
  what: a bank limit above what the plant allows
  file: type_bank_limit_range.yaml
  expect:
  - type_bank_limit_range.yaml
  - ownship.bank_limit_deg (line 6)
  - less than 85
- id: type_log_flag
  what: a sentence where a boolean belongs
  file: type_log_flag.yaml
  expect:
  - type_log_flag.yaml
  - log.mcap (line 14)
  - valid boolean
- id: type_duration_inf
  what: an infinite duration
  file: type_duration_inf.yaml
  expect:
  - type_duration_inf.yaml
  - simulation.duration_s (line 13)
  - finite number
- id: type_position_nan
  what: NaN in a position
  file: type_position_nan.yaml
  expect:
  - type_position_nan.yaml
  - ownship.position_m (line 4)
  - finite
- id: zero_tau_phi
  what: a zero bank lag
  file: zero_tau_phi.yaml
  expect:
  - zero_tau_phi.yaml
  - ownship.tau_phi_s (line 6)
  - greater than 0
- id: negative_tau_theta
  what: a negative pitch lag
  file: negative_tau_theta.yaml
  expect:
  - negative_tau_theta.yaml
  - ownship.tau_theta_s (line 6)
  - greater than 0
- id: zero_step
  what: a zero step
  file: zero_step.yaml
  expect:
  - zero_step.yaml
  - simulation.step_s (line 12)
  - greater than 0
- id: negative_step
  what: a negative step
  file: negative_step.yaml
  expect:
  - negative_step.yaml
  - simulation.step_s (line 12)
  - greater than 0
- id: zero_duration
  what: a zero duration
  file: zero_duration.yaml
  expect:
  - zero_duration.yaml
  - simulation.duration_s (line 13)
  - greater than 0
- id: negative_duration
  what: a negative duration
  file: negative_duration.yaml
  expect:
  - negative_duration.yaml
  - simulation.duration_s (line 13)
  - greater than 0
- id: zero_semi_axis
  what: a flat ellipsoid
  file: zero_semi_axis.yaml
  expect:
  - zero_semi_axis.yaml
  - targets[0].semi_axes_m (line 10)
  - '> 0'
- id: negative_semi_axis
  what: a negative semi-axis
  file: negative_semi_axis.yaml
  expect:
  - negative_semi_axis.yaml
  - targets[0].semi_axes_m (line 10)
  - '> 0'
- id: zero_substep
  what: a zero FMU sub-step
  file: zero_substep.yaml
  expect:
  - zero_substep.yaml
  - plant.max_substep_s (line 14)
  - greater than 0
- id: negative_latency
  what: a negative data-link latency
  file: negative_latency.yaml
  expect:
  - negative_latency.yaml
  - datalink.latency_s (line 14)
  - greater than or equal to 0
- id: zero_guidance_rate
  what: a zero guidance rate
  file: zero_guidance_rate.yaml
  expect:
  - zero_guidance_rate.yaml
  - guidance.rate_hz (line 14)
  - greater than 0
- id: duration_not_whole_steps
  what: 2.01 s is not a whole number of 0.05 s steps
  file: duration_not_whole_steps.yaml
  expect:
  - duration_not_whole_steps.yaml
  - simulation.duration_s = 2.01 s
  - whole number of steps
  - simulation.step_s = 0.05 s
- id: guidance_rate_not_dividing_step
  what: 1/30 s is not a whole number of 0.05 s steps
  file: guidance_rate_not_dividing_step.yaml
  expect:
  - guidance_rate_not_dividing_step.yaml
  - 1 / guidance.rate_hz
  - whole number of steps
- id: guidance_rate_faster_than_step
  what: guidance at 100 Hz on a 20 Hz master
  file: guidance_rate_faster_than_step.yaml
  expect:
  - guidance_rate_faster_than_step.yaml
  - 1 / guidance.rate_hz
  - whole number of steps
- id: datalink_rate_not_dividing_step
  what: a data-link period that is not whole steps
  file: datalink_rate_not_dividing_step.yaml
  expect:
  - datalink_rate_not_dividing_step.yaml
  - 1 / datalink.rate_hz
  - whole number of steps
- id: latency_not_whole_steps
  what: a latency that is not whole steps
  file: latency_not_whole_steps.yaml
  expect:
  - latency_not_whole_steps.yaml
  - datalink.latency_s = 0.07 s
  - whole number of steps
- id: too_many_steps
  what: 'a duration of a year at 10 ms: more steps than a run may have'
  file: too_many_steps.yaml
  expect:
  - too_many_steps.yaml
  - simulation.duration_s
  - steps
  - limit
- id: step_underflow
  what: a step so small the step count overflows
  file: step_underflow.yaml
  expect:
  - step_underflow.yaml
  - simulation
  - steps
- id: tau_too_short_for_substep
  what: a lag shorter than the plant's RK4 sub-step can follow
  file: tau_too_short_for_substep.yaml
  expect:
  - tau_too_short_for_substep.yaml
  - plant.max_substep_s = 0.01 s
  - ownship.tau_phi_s = 0.001 s
  - 0.0005 s
- id: start_inside_target
  what: the own UAV starts inside the target's ellipsoid
  file: start_inside_target.yaml
  expect:
  - start_inside_target.yaml
  - targets[0] (ahead)
  - starts inside
  - ellipsoid
- id: start_on_target_surface
  what: the own UAV starts exactly on the ellipsoid surface
  file: start_on_target_surface.yaml
  expect:
  - start_on_target_surface.yaml
  - targets[0] (ahead)
  - starts inside
- id: zero_own_speed
  what: the own UAV does not move
  file: zero_own_speed.yaml
  expect:
  - zero_own_speed.yaml
  - ownship (line 3)
  - velocity_mps
  - own speed is zero
- id: vertical_own_velocity
  what: 'straight up: no heading'
  file: vertical_own_velocity.yaml
  expect:
  - vertical_own_velocity.yaml
  - ownship (line 3)
  - velocity_mps
  - vertical
- id: target_faster
  what: a target faster than the own UAV
  file: target_faster.yaml
  expect:
  - target_faster.yaml
  - targets[0].velocity_mps (ahead)
  - 80.0 m/s
  - 60.0 m/s
  - slower than the own UAV
  - 'guidance.mode: off'
- id: target_as_fast
  what: a target exactly as fast as the own UAV
  file: target_as_fast.yaml
  expect:
  - target_as_fast.yaml
  - targets[0].velocity_mps (ahead)
  - not below the own speed
- id: goal_at_start
  what: the goal is where the own UAV starts
  file: goal_at_start.yaml
  expect:
  - goal_at_start.yaml
  - ownship.goal_m
  - ownship.position_m
- id: zero_nominal_direction
  what: a zero nominal direction
  file: zero_nominal_direction.yaml
  expect:
  - zero_nominal_direction.yaml
  - ownship (line 3)
  - nominal_direction
  - zero vector
- id: goal_and_nominal
  what: both a goal and a fixed direction
  file: goal_and_nominal.yaml
  expect:
  - goal_and_nominal.yaml
  - ownship (line 3)
  - goal_m or nominal_direction
- id: duplicate_target_names
  what: two targets of one name
  file: duplicate_target_names.yaml
  expect:
  - duplicate_target_names.yaml
  - targets[1].name
  - duplicate name 'ahead'
- id: reserved_target_name_uav
  what: a target named uav, the own UAV's frame in the log's /tf (issue 29, item 15)
  file: reserved_target_name_uav.yaml
  expect:
  - reserved_target_name_uav.yaml
  - targets[0].name
  - "'uav' is reserved"
- id: reserved_target_name_world
  what: a target named world, the log's fixed frame (issue 29, item 15)
  file: reserved_target_name_world.yaml
  expect:
  - reserved_target_name_world.yaml
  - targets[1].name
  - "'world' is reserved"
- id: too_many_targets
  what: '17 targets: the plant has 16 slots'
  file: too_many_targets.yaml
  expect:
  - too_many_targets.yaml
  - targets (line 6)
  - at most 16 items
- id: fmu_missing
  what: an FMU file that is not there
  file: fmu_missing.yaml
  expect:
  - nowhere/plant.fmu
  - FMU file not found
- id: fmu_not_a_zip
  what: a text file named .fmu
  file: fmu_not_a_zip.yaml
  make:
    garbage.fmu: text
  expect:
  - garbage.fmu
  - not a readable FMU
- id: fmu_empty_file
  what: an empty .fmu file
  file: fmu_empty_file.yaml
  make:
    empty.fmu: empty
  expect:
  - empty.fmu
  - not a readable FMU
- id: fmu_no_model_description
  what: a zip without modelDescription.xml
  file: fmu_no_model_description.yaml
  make:
    nomd.fmu: no_model_description
  expect:
  - nomd.fmu
  - not a readable FMU
  - modelDescription.xml
- id: fmu_broken_xml
  what: a modelDescription.xml that is not well-formed XML
  file: fmu_broken_xml.yaml
  make:
    broken.fmu: broken_xml
  expect:
  - broken.fmu
  - not a readable FMU
- id: fmu_model_exchange_only
  what: a model-exchange FMU (no co-simulation interface)
  file: fmu_model_exchange_only.yaml
  make:
    me_only.fmu: model_exchange
  expect:
  - me_only.fmu
  - no co-simulation interface
  - model exchange
- id: fmu_builtin_rewritten_as_model_exchange
  what: the built-in plant FMU with its XML rewritten to model exchange only
  file: fmu_builtin_rewritten_as_model_exchange.yaml
  make:
    uav_me.fmu: builtin_as_model_exchange
  expect:
  - uav_me.fmu
  - no co-simulation interface
- id: fmu_fmi1
  what: an FMI 1.0 co-simulation FMU
  file: fmu_fmi1.yaml
  make:
    fmi1.fmu: fmi1
  expect:
  - fmi1.fmu
  - FMI version 1.0
  - not supported
- id: fmu_missing_input
  what: an FMU without the phi_com input (it calls it phi_cmd)
  file: fmu_missing_input.yaml
  make:
    no_phi_com.fmu: builtin_rename:phi_com=phi_cmd
  expect:
  - no_phi_com.fmu
  - input 'phi_com' is not a variable of the FMU
  - phi_cmd
- id: fmu_missing_output
  what: an FMU without the target1_x output the scenario's target needs
  file: fmu_missing_output.yaml
  make:
    no_target1_x.fmu: builtin_rename:target1_x=target1_east
  expect:
  - no_target1_x.fmu
  - output 'target1_x' is not a variable of the FMU
- id: fmu_input_is_local
  what: an FMU whose theta_com is a local variable, not an input
  file: fmu_input_is_local.yaml
  make:
    theta_com_local.fmu: builtin_causality:theta_com=local
  expect:
  - theta_com_local.fmu
  - input 'theta_com' has causality 'local'
- id: fmu_missing_parameter
  what: an FMU without the target1_a parameter the scenario sets
  file: fmu_missing_parameter.yaml
  make:
    no_target1_a.fmu: builtin_rename:target1_a=target1_semi_a
  expect:
  - no_target1_a.fmu
  - parameter 'target1_a' is not a variable of the FMU
- id: fmu_is_a_directory
  what: a folder where the FMU file should be
  file: fmu_is_a_directory.yaml
  make:
    folder.fmu: directory
  expect:
  - folder.fmu
  - FMU
- id: scenario_missing
  what: a scenario file that is not there
  args:
  - run
  - '{tmp}/no_such_scenario.yaml'
  - --log-dir
  - '{logs}'
  expect:
  - no_such_scenario.yaml
  - scenario file not found
- id: scenario_is_directory
  what: a folder given as the scenario
  args:
  - run
  - '{tmp}/a_folder.yaml'
  - --log-dir
  - '{logs}'
  make:
    a_folder.yaml: directory
  expect:
  - a_folder.yaml
  - cannot read scenario file
- id: scenario_not_utf8
  what: a scenario file that is not UTF-8 text
  args:
  - run
  - '{tmp}/latin1.yaml'
  - --log-dir
  - '{logs}'
  make:
    latin1.yaml: latin1
  expect:
  - latin1.yaml
  - cannot read scenario file
- id: gains_missing
  what: a tracker gains file that is not there
  file: gains_missing.yaml
  expect:
  - no_gains.yaml
  - gains file not found
- id: gains_wrong_step
  what: gains designed for another step
  file: gains_wrong_step.yaml
  make:
    gains_h001.yaml: gains:0.01
  expect:
  - gains_h001.yaml
  - step_s = 0.01 s
  - simulation.step_s is 0.05 s
- id: realtime_zero
  what: --realtime 0
  file: realtime_zero.yaml
  args:
  - run
  - '{file}'
  - --log-dir
  - '{logs}'
  - --realtime
  - '0'
  expect:
  - --realtime
  - '> 0'
- id: json_is_directory
  what: --json pointing at a folder
  file: json_is_directory.yaml
  args:
  - run
  - '{file}'
  - --log-dir
  - '{logs}'
  - --json
  - '{tmp}'
  expect:
  - --json
  - is a directory
- id: log_dir_is_a_file
  what: --log-dir pointing at a file
  file: log_dir_is_a_file.yaml
  args:
  - run
  - '{file}'
  - --log-dir
  - '{tmp}/log_dir_is_a_file.yaml'
  expect:
  - log_dir_is_a_file.yaml
  - not a folder
- id: analyze_not_mcap
  what: cosim analyze on a YAML file
  file: analyze_not_mcap.yaml
  args:
  - analyze
  - '{file}'
  - --no-figures
  expect:
  - analyze_not_mcap.yaml
  - not an MCAP file
- id: analyze_missing_log
  what: cosim analyze on a log that is not there
  args:
  - analyze
  - '{logs}/gone.mcap'
  - --no-figures
  expect:
  - gone.mcap
  - log file not found
# -- bounded YAML: alias bombs, deep nesting (issue 18, item 2) -------------------------
- id: yaml_alias_bomb
  what: nine levels of anchors and aliases under description (792 bytes, 10^9 values)
  file: yaml_alias_bomb.yaml
  expect:
  - yaml_alias_bomb.yaml
  - line 3
  - expand to more than 100,000 values
- id: yaml_nested_too_deep
  what: a list nested 5,000 levels deep (past the YAML parser's recursion)
  file: yaml_nested_too_deep.yaml
  expect:
  - yaml_nested_too_deep.yaml
  - nested too deeply
- id: yaml_nested_deep_map
  what: a mapping nested 40 levels deep
  file: yaml_nested_deep_map.yaml
  expect:
  - yaml_nested_deep_map.yaml
  - nested too deeply
  - more than 32 levels
- id: map_alias_bomb
  what: a port map holding an alias bomb
  file: map_alias_bomb.yaml
  make:
    bomb.map.yaml: alias_bomb_map
  expect:
  - bomb.map.yaml
  - expand to more than 100,000 values
- id: gains_alias_bomb
  what: a gains file holding an alias bomb
  file: gains_alias_bomb.yaml
  make:
    bomb.gains.yaml: alias_bomb_gains
  expect:
  - bomb.gains.yaml
  - expand to more than 100,000 values
- id: sweep_alias_bomb
  what: a sweep file whose vary values are an alias bomb
  args:
  - sweep
  - '{tmp}/bomb.sweep.yaml'
  - --no-progress
  - --out
  - '{tmp}/table.csv'
  make:
    bomb.sweep.yaml: alias_bomb_sweep
  expect:
  - bomb.sweep.yaml
  - expand to more than 100,000 values
# -- bounded reads (item 3) -------------------------------------------------------------
- id: scenario_dev_zero
  what: the scenario is /dev/zero (endless zeros)
  args:
  - run
  - /dev/zero
  - --log-dir
  - '{logs}'
  expect:
  - /dev/zero
  - scenario file is larger than the limit of 1 MiB
- id: scenario_dev_urandom
  what: the scenario is /dev/urandom (endless random bytes)
  args:
  - run
  - /dev/urandom
  - --log-dir
  - '{logs}'
  expect:
  - /dev/urandom
  - larger than the limit of 1 MiB
- id: gains_dev_zero
  what: tracker.gains pointing at /dev/zero
  file: gains_dev_zero.yaml
  expect:
  - /dev/zero
  - gains file is larger than the limit
- id: map_dev_urandom
  what: plant.map pointing at /dev/urandom
  file: map_dev_urandom.yaml
  expect:
  - /dev/urandom
  - port map file is larger than the limit
- id: sweep_dev_zero
  what: cosim sweep on /dev/zero
  args:
  - sweep
  - /dev/zero
  - --vary
  - tau=1
  - --no-progress
  - --out
  - '{tmp}/table.csv'
  expect:
  - /dev/zero
  - larger than the limit
- id: analyze_dev_urandom
  what: cosim analyze on /dev/urandom
  args:
  - analyze
  - /dev/urandom
  - --no-figures
  expect:
  - /dev/urandom
  - not an MCAP file
# -- strict numbers (item 15) -------------------------------------------------------------
- id: type_position_booleans
  what: '[true, false, 1000] as a position (it flew from [1, 0, 1000])'
  file: type_position_booleans.yaml
  expect:
  - type_position_booleans.yaml
  - ownship.position_m[0] (line 4)
  - ownship.position_m[1] (line 4)
  - a boolean is not a number
- id: type_quoted_number
  what: '"0.05" (text) as the step (it became a number)'
  file: type_quoted_number.yaml
  expect:
  - type_quoted_number.yaml
  - simulation.step_s (line 12)
  - valid number
  - a quoted number is text
- id: type_quoted_speed
  what: quoted numbers in a velocity
  file: type_quoted_speed.yaml
  expect:
  - type_quoted_speed.yaml
  - ownship.velocity_mps[0] (line 5)
  - a quoted number is text
- id: type_boolean_seed
  what: 'seed: true'
  file: type_boolean_seed.yaml
  expect:
  - type_boolean_seed.yaml
  - seed (line 3)
  - valid integer
# -- numeric edges (item 9) -----------------------------------------------------------------
- id: scene_rate_tiny
  what: 'log.scene_rate_hz: 1e-310 (1 / (rate step) overflowed: OverflowError)'
  file: scene_rate_tiny.yaml
  expect:
  - scene_rate_tiny.yaml
  - log.scene_rate_hz = 1e-310 Hz
  - accepted
- id: log_compression_unknown
  what: 'log.compression: gzip (the writer has lz4, zstd and none)'
  file: log_compression_unknown.yaml
  expect:
  - log_compression_unknown.yaml
  - log.compression
  - line 4
  - "'lz4', 'zstd' or 'none'"
- id: scene_rate_denormal
  what: 'log.scene_rate_hz: 5e-324 (rate step underflowed to 0: ZeroDivisionError)'
  file: scene_rate_denormal.yaml
  expect:
  - scene_rate_denormal.yaml
  - log.scene_rate_hz
  - accepted
- id: start_time_huge
  what: 'simulation.start_s: 1e11 (log times overflowed uint64 after the file was made)'
  file: start_time_huge.yaml
  expect:
  - start_time_huge.yaml
  - simulation.start_s (line 14)
  - less than or equal to 1000000000
# -- port maps (item 11) -------------------------------------------------------------------
- id: map_duplicate_key
  what: a port map giving ownship.bank_cmd twice (scenarios refuse this, maps kept the last)
  file: map_duplicate_key.yaml
  make:
    dup.map.yaml: duplicate_map
  expect:
  - dup.map.yaml
  - ownship.bank_cmd (line 5)
  - duplicate key (first given on line 3)
# -- FMUs that cannot be instantiated, unsafe archives (item 6) ----------------------------
- id: fmu_no_binary_for_platform
  what: an FMU with a binary for win64 only (it gave an internal error)
  file: fmu_no_binary_for_platform.yaml
  make:
    win64_only.fmu: builtin_platform:win64
  expect:
  - win64_only.fmu
  - cannot be instantiated
  - no binary for this platform
  - binaries/linux64/UAVPlant.so
  - 'it has binaries for: win64'
- id: check_fmu_no_binary_for_platform
  what: cosim check-fmu on an FMU without a binary for this platform (it said OK)
  args:
  - check-fmu
  - '{tmp}/win64_only.fmu'
  - --no-variables
  make:
    win64_only.fmu: builtin_platform:win64
  expect:
  - win64_only.fmu
  - no binary for this platform
- id: fmu_corrupt_library
  what: an FMU whose shared library is garbage
  file: fmu_corrupt_library.yaml
  make:
    corrupt_so.fmu: builtin_corrupt_library
  expect:
  - corrupt_so.fmu
  - cannot be instantiated
  - binaries/linux64/UAVPlant.so
- id: fmu_constructor_raises
  what: a pythonfmu FMU whose model constructor raises (fmi2Instantiate returns NULL)
  file: fmu_constructor_raises.yaml
  make:
    construct.fmu: faulty:construct
  expect:
  - construct.fmu
  - FMU 'plant' cannot be instantiated
  - Failed to instantiate
- id: fmu_absolute_entry
  what: an FMU with a zip entry at an absolute path
  file: fmu_absolute_entry.yaml
  make:
    absolute.fmu: builtin_extra:/tmp/cosim-evil.txt
  expect:
  - absolute.fmu
  - not a safe FMU
  - '/tmp/cosim-evil.txt'
  - absolute path
- id: check_fmu_absolute_entry
  what: cosim check-fmu on an FMU with an absolute zip entry (it said OK)
  args:
  - check-fmu
  - '{tmp}/absolute.fmu'
  make:
    absolute.fmu: builtin_extra:/tmp/cosim-evil.txt
  expect:
  - absolute.fmu
  - not a safe FMU
  - absolute path
- id: fmu_backslash_entry
  what: an FMU with a zip entry named with backslashes
  file: fmu_backslash_entry.yaml
  make:
    backslash.fmu: builtin_extra:resources\evil.txt
  expect:
  - backslash.fmu
  - not a safe FMU
  - backslash
- id: fmu_parent_entry
  what: an FMU with a zip entry that climbs out of the archive
  file: fmu_parent_entry.yaml
  make:
    parent.fmu: builtin_extra:resources/../../evil.txt
  expect:
  - parent.fmu
  - not a safe FMU
  - "'..'"
- id: fmu_zip_bomb
  what: an FMU of 6 MB that unpacks to 1.1 GiB of zeros
  file: fmu_zip_bomb.yaml
  make:
    bomb.fmu: zip_bomb
  expect:
  - bomb.fmu
  - unpacks to 1,120 MiB
  - limit of 1,024 MiB
- id: map_two_roles
  what: one variable for two roles (psi0 as initial.heading and initial.bank)
  file: map_two_roles.yaml
  make:
    Plant.fmu: builtin_copy
    two_roles.map.yaml: map:two_roles
  expect:
  - two_roles.map.yaml
  - the port map does not fit Plant.fmu
  - "initial.bank.var: 'psi0' is also initial.heading.var"
- id: map_start_check
  what: a map without the start state; the start check named neither the map nor the key
  file: map_start_check.yaml
  make:
    Plant.fmu: builtin_copy
    no_initial.map.yaml: map:no_initial
  expect:
  - no_initial.map.yaml
  - does not start where the scenario does
  - 'initial.position (not mapped): own UAV (Plant.fmu): starts at'
- id: map_nested_too_deep
  what: a port map nested 5,000 levels deep (it gave a RecursionError)
  file: map_nested_too_deep.yaml
  make:
    deep.map.yaml: deep_map
  expect:
  - deep.map.yaml
  - nested too deeply
# -- the doStep watchdog (item 8) -----------------------------------------------------------
- id: step_timeout_zero
  what: 'simulation.step_timeout_s: 0'
  file: step_timeout_zero.yaml
  expect:
  - step_timeout_zero.yaml
  - simulation.step_timeout_s (line 14)
  - greater than or equal to 0.001
- id: step_timeout_flag_negative
  what: --step-timeout -1
  file: step_timeout_zero.yaml
  args:
  - run
  - '{file}'
  - --log-dir
  - '{logs}'
  - --step-timeout
  - '-1'
  expect:
  - --step-timeout
  - '> 0'
# -- bad flags (item 14) -------------------------------------------------------------------
- id: scheduler_not_an_address
  what: --scheduler "not a url" (an internal ValueError)
  file: json_is_directory.yaml
  args:
  - sweep
  - '{file}'
  - --vary
  - tau=0.5,1
  - --scheduler
  - not a url
  - --out
  - '{tmp}/table.csv'
  expect:
  - --scheduler 'not a url'
  - not a Dask scheduler address
  - tcp://HOST:PORT
- id: encounters_negative_seed
  what: encounters --seed -5 (an internal ValueError from numpy)
  args:
  - encounters
  - --n
  - '2'
  - --seed
  - '-5'
  - --out
  - '{tmp}/table.csv'
  expect:
  - --seed
  - from 0 to 2**63 - 1
  - got -5
- id: encounters_n_huge
  what: encounters --n 1000000000 (it built the whole list first, silently, for minutes)
  args:
  - encounters
  - --n
  - '1000000000'
  - --out
  - '{tmp}/table.csv'
  expect:
  - --n
  - from 1 to 100,000
  - 1,000,000,000
- id: encounters_grid_huge
  what: encounters --n 1000 crossed with a 1,000-value --vary grid
  args:
  - encounters
  - --n
  - '1000'
  - --vary
  - 'guidance.look_ahead_s={values}'
  - --out
  - '{tmp}/table.csv'
  expect:
  - 1,000,000 cases
  - more than the 200,000
- id: sweep_grid_huge
  what: a sweep grid of 1,000,000 cases
  file: json_is_directory.yaml
  args:
  - sweep
  - '{file}'
  - --vary
  - 'tau={values}'
  - --vary
  - 'ownship.bank_limit_deg={values}'
  - --out
  - '{tmp}/table.csv'
  expect:
  - 1,000,000 cases
  - more than the 200,000
- id: plant_build_out_in_proc
  what: plant build --out /proc/pb (an internal OSError after the build)
  args:
  - plant
  - build
  - --out
  - /proc/pb
  expect:
  - --out /proc/pb
  - cannot write in /proc
# -- sweeps (item 15) ----------------------------------------------------------------------
- id: sweep_every_case_invalid
  what: a sweep whose every case the loader refuses (it ran them all and exited 0)
  file: json_is_directory.yaml
  args:
  - sweep
  - '{file}'
  - --vary
  - tau=-1,0
  - --out
  - '{tmp}/table.csv'
  expect:
  - json_is_directory.yaml
  - none of the 2 cases is valid
  - 'case 0: 2 problems'
  - 'ownship.tau_phi_s: Input should be greater than 0 (got -1)'
- id: sweep_vary_twice
  what: the same --vary key twice (the last one silently won)
  file: json_is_directory.yaml
  args:
  - sweep
  - '{file}'
  - --vary
  - tau=0.5
  - --vary
  - tau=1,2
  - --out
  - '{tmp}/table.csv'
  expect:
  - '--vary tau: given twice'
- id: sweep_vary_overlapping_aliases
  what: two axes setting the same key (tau and tau_phi both set ownship.tau_phi_s)
  file: json_is_directory.yaml
  args:
  - sweep
  - '{file}'
  - --vary
  - tau=0.5,1
  - --vary
  - tau_phi=1,2
  - --out
  - '{tmp}/table.csv'
  expect:
  - both set ownship.tau_phi_s
- id: sweep_set_twice
  what: the same --set key twice
  file: json_is_directory.yaml
  args:
  - sweep
  - '{file}'
  - --vary
  - tau=0.5,1
  - --set
  - guidance.margin=1.1
  - --set
  - guidance.margin=1.2
  - --out
  - '{tmp}/table.csv'
  expect:
  - '--set guidance.margin: given twice'
- id: encounters_vary_twice
  what: the same --vary key twice in encounters
  args:
  - encounters
  - --n
  - '2'
  - --vary
  - tau=0.5
  - --vary
  - tau=1
  - --out
  - '{tmp}/table.csv'
  expect:
  - '--vary tau: given twice'
- id: manoeuvres_out_of_order
  what: a target's manoeuvre times that do not increase
  file: manoeuvres_out_of_order.yaml
  expect:
  - manoeuvres_out_of_order.yaml
  - targets[0].manoeuvres
  - line 11
  - 'manoeuvre times must increase: at_s = 4 s follows at_s = 5 s'
- id: track_missing_file
  what: a recorded track whose file does not exist
  file: track_missing_file.yaml
  expect:
  - track_missing_file.yaml
  - targets[0].track (recorded)
  - cannot read the track
  - no_such_track.csv
- id: daa_no_units_line
  what: a .daa file whose header is followed by data, not the units line
  file: daa_no_units_line.daa
  expect:
  - daa_no_units_line.daa
  - line 2
  - units line
- id: daa_unknown_unit
  what: a .daa column in a unit the reader does not know
  file: daa_unknown_unit.daa
  expect:
  - daa_unknown_unit.daa
  - line 2
  - unknown unit [furlong]
  - "'sz'"
  - '[ft]'
- id: daa_wrong_column_count
  what: a .daa row with one value too few
  file: daa_wrong_column_count.daa
  expect:
  - daa_wrong_column_count.daa
  - line 4
  - 7 values for 8 columns
- id: daa_not_a_number
  what: a .daa row with a word where a number belongs
  file: daa_not_a_number.daa
  expect:
  - daa_not_a_number.daa
  - line 4
  - "'abc' is not a number"
- id: daa_no_ownship
  what: a .daa file with a header and units but no aircraft rows
  file: daa_no_ownship.daa
  expect:
  - daa_no_ownship.daa
  - no ownship
  - line 3
- id: datalink_negative_sigma
  what: a negative report position sigma on the link (over a preset)
  file: datalink_negative_sigma.yaml
  expect:
  - datalink_negative_sigma.yaml
  - datalink.errors.sigma_h_m (line 16)
  - greater than or equal to 0
- id: target_negative_velocity_sigma
  what: a negative report velocity sigma on one target
  file: target_negative_velocity_sigma.yaml
  expect:
  - target_negative_velocity_sigma.yaml
  - targets[0].report_errors.sigma_vel_h_mps (line 11)
  - greater than or equal to 0
- id: datalink_p_miss_above_one
  what: a missed-report probability outside [0, 1]
  file: datalink_p_miss_above_one.yaml
  expect:
  - datalink_p_miss_above_one.yaml
  - datalink.errors.p_miss (line 15)
  - less than or equal to 1
- id: datalink_unknown_preset
  what: a data-link preset that does not exist
  file: datalink_unknown_preset.yaml
  expect:
  - datalink_unknown_preset.yaml
  - datalink.preset (line 15)
  - "'noise_free' or 'adsb'"
  - radar9000
- id: datalink_unknown_estimator
  what: a state estimator that does not exist
  file: datalink_unknown_estimator.yaml
  expect:
  - datalink_unknown_estimator.yaml
  - datalink.estimator (line 15)
  - off, kalman, imm
  - particle
- id: inflation_negative_z
  what: a negative region-inflation z-score
  file: inflation_negative_z.yaml
  expect:
  - inflation_negative_z.yaml
  - guidance.inflation.h_pos_z (line 15)
  - greater than or equal to 0
- id: prediction_unknown
  what: a target prediction that does not exist
  file: prediction_unknown.yaml
  expect:
  - prediction_unknown.yaml
  - guidance.prediction (line 15)
  - constant_velocity
  - turning
  - circular
- id: guidance_bands_verify
  what: the bands mode with the plant-verified look-ahead
  file: guidance_bands_verify.yaml
  expect:
  - guidance_bands_verify.yaml
  - guidance
  - verify
  - mode bands
