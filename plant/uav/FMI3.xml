<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="UAVPlant" instantiationToken="@INSTANTIATION_TOKEN@"
  description="Own UAV (constant-speed point mass, coordinated turn, first-order bank and pitch lags) and 16 targets, at constant velocity or manoeuvring, with ellipsoidal protection regions"
  generationTool="uav-cosim plant.xmlgen" variableNamingConvention="flat"
  version="1">
  <CoSimulation modelIdentifier="UAVPlant" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" maxOutputDerivativeOrder="0"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors, always reported, each naming the variable or call at fault"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="200" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time" unit="s"/>
    <Float64 name="phi_com" valueReference="1" causality="input" variability="continuous" description="Commanded bank angle (clamped to +-phi_clamp)" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="theta_com" valueReference="2" causality="input" variability="continuous" description="Commanded flight-path angle, positive up" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="V" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Own speed (constant)" unit="m/s" start="187.14967272212903"/>
    <Float64 name="tau_phi" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Bank lag time constant" unit="s" start="0.5"/>
    <Float64 name="tau_theta" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Flight-path angle lag time constant" unit="s" start="0.5"/>
    <Float64 name="g" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration" unit="m/s2" start="9.80665"/>
    <Float64 name="x0" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="Initial position east" unit="m" start="10000.0"/>
    <Float64 name="y0" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="Initial position north" unit="m" start="20000.0"/>
    <Float64 name="z0" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="Initial altitude (z up)" unit="m" start="7000.0"/>
    <Float64 name="psi0" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="Initial heading from +x, counter-clockwise" unit="rad" displayUnit="deg" start="-2.0647376957144776"/>
    <Float64 name="theta0" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="Initial flight-path angle, positive up" unit="rad" displayUnit="deg" start="-0.6617285012162889"/>
    <Float64 name="phi0" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="Initial bank angle" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="max_substep" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="Largest RK4 sub-step inside doStep" unit="s" start="0.01"/>
    <Float64 name="phi_clamp" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="Bank limit, in (0, pi/2)" unit="rad" displayUnit="deg" start="1.4835298641951802"/>
    <Boolean name="ownship_active" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="Simulate the own UAV; when false it is frozen and its outputs are zero" start="true"/>
    <Float64 name="x" valueReference="30" causality="output" variability="continuous" description="Position east" unit="m"/>
    <Float64 name="y" valueReference="31" causality="output" variability="continuous" description="Position north" unit="m"/>
    <Float64 name="z" valueReference="32" causality="output" variability="continuous" description="Altitude (z up)" unit="m"/>
    <Float64 name="vx" valueReference="33" causality="output" variability="continuous" description="Velocity east" unit="m/s"/>
    <Float64 name="vy" valueReference="34" causality="output" variability="continuous" description="Velocity north" unit="m/s"/>
    <Float64 name="vz" valueReference="35" causality="output" variability="continuous" description="Vertical velocity (up)" unit="m/s"/>
    <Float64 name="psi" valueReference="36" causality="output" variability="continuous" description="Heading from +x, counter-clockwise, wrapped to (-pi, pi]" unit="rad" displayUnit="deg"/>
    <Float64 name="theta" valueReference="37" causality="output" variability="continuous" description="Flight-path angle, positive up" unit="rad" displayUnit="deg"/>
    <Float64 name="phi" valueReference="38" causality="output" variability="continuous" description="Bank angle" unit="rad" displayUnit="deg"/>
    <Float64 name="V_H" valueReference="39" causality="output" variability="continuous" description="Horizontal speed V cos(theta)" unit="m/s"/>
    <Boolean name="target1_active" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Target 1: Slot in use" start="false"/>
    <Float64 name="target1_x0" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Target 1: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target1_y0" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Target 1: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target1_z0" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Target 1: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target1_vx0" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Target 1: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target1_vy0" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Target 1: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target1_vz0" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Target 1: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target1_a" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Target 1: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target1_b" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="Target 1: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target1_c" valueReference="109" causality="parameter" variability="fixed" initial="exact" description="Target 1: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target1_x" valueReference="110" causality="output" variability="continuous" description="Target 1: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target1_y" valueReference="111" causality="output" variability="continuous" description="Target 1: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target1_z" valueReference="112" causality="output" variability="continuous" description="Target 1: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target1_vx" valueReference="113" causality="output" variability="continuous" description="Target 1: Velocity east" unit="m/s"/>
    <Float64 name="target1_vy" valueReference="114" causality="output" variability="continuous" description="Target 1: Velocity north" unit="m/s"/>
    <Float64 name="target1_vz" valueReference="115" causality="output" variability="continuous" description="Target 1: Vertical velocity" unit="m/s"/>
    <Int32 name="target1_manoeuvres" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="Target 1: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target1_m1_at" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target1_m1_turn_rate" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target1_m1_vertical_rate" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target1_m1_accel" valueReference="123" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target1_m2_at" valueReference="124" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target1_m2_turn_rate" valueReference="125" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target1_m2_vertical_rate" valueReference="126" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target1_m2_accel" valueReference="127" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target1_m3_at" valueReference="128" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target1_m3_turn_rate" valueReference="129" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target1_m3_vertical_rate" valueReference="130" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target1_m3_accel" valueReference="131" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target1_m4_at" valueReference="132" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target1_m4_turn_rate" valueReference="133" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target1_m4_vertical_rate" valueReference="134" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target1_m4_accel" valueReference="135" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target1_m5_at" valueReference="136" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target1_m5_turn_rate" valueReference="137" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target1_m5_vertical_rate" valueReference="138" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target1_m5_accel" valueReference="139" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target1_m6_at" valueReference="140" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target1_m6_turn_rate" valueReference="141" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target1_m6_vertical_rate" valueReference="142" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target1_m6_accel" valueReference="143" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target1_m7_at" valueReference="144" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target1_m7_turn_rate" valueReference="145" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target1_m7_vertical_rate" valueReference="146" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target1_m7_accel" valueReference="147" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target1_m8_at" valueReference="148" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target1_m8_turn_rate" valueReference="149" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target1_m8_vertical_rate" valueReference="150" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target1_m8_accel" valueReference="151" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target2_active" valueReference="200" causality="parameter" variability="fixed" initial="exact" description="Target 2: Slot in use" start="false"/>
    <Float64 name="target2_x0" valueReference="201" causality="parameter" variability="fixed" initial="exact" description="Target 2: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target2_y0" valueReference="202" causality="parameter" variability="fixed" initial="exact" description="Target 2: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target2_z0" valueReference="203" causality="parameter" variability="fixed" initial="exact" description="Target 2: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target2_vx0" valueReference="204" causality="parameter" variability="fixed" initial="exact" description="Target 2: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target2_vy0" valueReference="205" causality="parameter" variability="fixed" initial="exact" description="Target 2: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target2_vz0" valueReference="206" causality="parameter" variability="fixed" initial="exact" description="Target 2: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target2_a" valueReference="207" causality="parameter" variability="fixed" initial="exact" description="Target 2: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target2_b" valueReference="208" causality="parameter" variability="fixed" initial="exact" description="Target 2: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target2_c" valueReference="209" causality="parameter" variability="fixed" initial="exact" description="Target 2: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target2_x" valueReference="210" causality="output" variability="continuous" description="Target 2: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target2_y" valueReference="211" causality="output" variability="continuous" description="Target 2: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target2_z" valueReference="212" causality="output" variability="continuous" description="Target 2: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target2_vx" valueReference="213" causality="output" variability="continuous" description="Target 2: Velocity east" unit="m/s"/>
    <Float64 name="target2_vy" valueReference="214" causality="output" variability="continuous" description="Target 2: Velocity north" unit="m/s"/>
    <Float64 name="target2_vz" valueReference="215" causality="output" variability="continuous" description="Target 2: Vertical velocity" unit="m/s"/>
    <Int32 name="target2_manoeuvres" valueReference="216" causality="parameter" variability="fixed" initial="exact" description="Target 2: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target2_m1_at" valueReference="220" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target2_m1_turn_rate" valueReference="221" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target2_m1_vertical_rate" valueReference="222" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target2_m1_accel" valueReference="223" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target2_m2_at" valueReference="224" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target2_m2_turn_rate" valueReference="225" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target2_m2_vertical_rate" valueReference="226" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target2_m2_accel" valueReference="227" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target2_m3_at" valueReference="228" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target2_m3_turn_rate" valueReference="229" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target2_m3_vertical_rate" valueReference="230" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target2_m3_accel" valueReference="231" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target2_m4_at" valueReference="232" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target2_m4_turn_rate" valueReference="233" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target2_m4_vertical_rate" valueReference="234" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target2_m4_accel" valueReference="235" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target2_m5_at" valueReference="236" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target2_m5_turn_rate" valueReference="237" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target2_m5_vertical_rate" valueReference="238" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target2_m5_accel" valueReference="239" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target2_m6_at" valueReference="240" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target2_m6_turn_rate" valueReference="241" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target2_m6_vertical_rate" valueReference="242" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target2_m6_accel" valueReference="243" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target2_m7_at" valueReference="244" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target2_m7_turn_rate" valueReference="245" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target2_m7_vertical_rate" valueReference="246" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target2_m7_accel" valueReference="247" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target2_m8_at" valueReference="248" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target2_m8_turn_rate" valueReference="249" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target2_m8_vertical_rate" valueReference="250" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target2_m8_accel" valueReference="251" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target3_active" valueReference="300" causality="parameter" variability="fixed" initial="exact" description="Target 3: Slot in use" start="false"/>
    <Float64 name="target3_x0" valueReference="301" causality="parameter" variability="fixed" initial="exact" description="Target 3: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target3_y0" valueReference="302" causality="parameter" variability="fixed" initial="exact" description="Target 3: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target3_z0" valueReference="303" causality="parameter" variability="fixed" initial="exact" description="Target 3: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target3_vx0" valueReference="304" causality="parameter" variability="fixed" initial="exact" description="Target 3: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target3_vy0" valueReference="305" causality="parameter" variability="fixed" initial="exact" description="Target 3: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target3_vz0" valueReference="306" causality="parameter" variability="fixed" initial="exact" description="Target 3: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target3_a" valueReference="307" causality="parameter" variability="fixed" initial="exact" description="Target 3: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target3_b" valueReference="308" causality="parameter" variability="fixed" initial="exact" description="Target 3: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target3_c" valueReference="309" causality="parameter" variability="fixed" initial="exact" description="Target 3: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target3_x" valueReference="310" causality="output" variability="continuous" description="Target 3: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target3_y" valueReference="311" causality="output" variability="continuous" description="Target 3: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target3_z" valueReference="312" causality="output" variability="continuous" description="Target 3: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target3_vx" valueReference="313" causality="output" variability="continuous" description="Target 3: Velocity east" unit="m/s"/>
    <Float64 name="target3_vy" valueReference="314" causality="output" variability="continuous" description="Target 3: Velocity north" unit="m/s"/>
    <Float64 name="target3_vz" valueReference="315" causality="output" variability="continuous" description="Target 3: Vertical velocity" unit="m/s"/>
    <Int32 name="target3_manoeuvres" valueReference="316" causality="parameter" variability="fixed" initial="exact" description="Target 3: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target3_m1_at" valueReference="320" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target3_m1_turn_rate" valueReference="321" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target3_m1_vertical_rate" valueReference="322" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target3_m1_accel" valueReference="323" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target3_m2_at" valueReference="324" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target3_m2_turn_rate" valueReference="325" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target3_m2_vertical_rate" valueReference="326" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target3_m2_accel" valueReference="327" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target3_m3_at" valueReference="328" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target3_m3_turn_rate" valueReference="329" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target3_m3_vertical_rate" valueReference="330" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target3_m3_accel" valueReference="331" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target3_m4_at" valueReference="332" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target3_m4_turn_rate" valueReference="333" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target3_m4_vertical_rate" valueReference="334" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target3_m4_accel" valueReference="335" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target3_m5_at" valueReference="336" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target3_m5_turn_rate" valueReference="337" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target3_m5_vertical_rate" valueReference="338" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target3_m5_accel" valueReference="339" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target3_m6_at" valueReference="340" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target3_m6_turn_rate" valueReference="341" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target3_m6_vertical_rate" valueReference="342" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target3_m6_accel" valueReference="343" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target3_m7_at" valueReference="344" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target3_m7_turn_rate" valueReference="345" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target3_m7_vertical_rate" valueReference="346" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target3_m7_accel" valueReference="347" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target3_m8_at" valueReference="348" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target3_m8_turn_rate" valueReference="349" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target3_m8_vertical_rate" valueReference="350" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target3_m8_accel" valueReference="351" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target4_active" valueReference="400" causality="parameter" variability="fixed" initial="exact" description="Target 4: Slot in use" start="false"/>
    <Float64 name="target4_x0" valueReference="401" causality="parameter" variability="fixed" initial="exact" description="Target 4: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target4_y0" valueReference="402" causality="parameter" variability="fixed" initial="exact" description="Target 4: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target4_z0" valueReference="403" causality="parameter" variability="fixed" initial="exact" description="Target 4: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target4_vx0" valueReference="404" causality="parameter" variability="fixed" initial="exact" description="Target 4: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target4_vy0" valueReference="405" causality="parameter" variability="fixed" initial="exact" description="Target 4: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target4_vz0" valueReference="406" causality="parameter" variability="fixed" initial="exact" description="Target 4: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target4_a" valueReference="407" causality="parameter" variability="fixed" initial="exact" description="Target 4: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target4_b" valueReference="408" causality="parameter" variability="fixed" initial="exact" description="Target 4: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target4_c" valueReference="409" causality="parameter" variability="fixed" initial="exact" description="Target 4: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target4_x" valueReference="410" causality="output" variability="continuous" description="Target 4: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target4_y" valueReference="411" causality="output" variability="continuous" description="Target 4: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target4_z" valueReference="412" causality="output" variability="continuous" description="Target 4: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target4_vx" valueReference="413" causality="output" variability="continuous" description="Target 4: Velocity east" unit="m/s"/>
    <Float64 name="target4_vy" valueReference="414" causality="output" variability="continuous" description="Target 4: Velocity north" unit="m/s"/>
    <Float64 name="target4_vz" valueReference="415" causality="output" variability="continuous" description="Target 4: Vertical velocity" unit="m/s"/>
    <Int32 name="target4_manoeuvres" valueReference="416" causality="parameter" variability="fixed" initial="exact" description="Target 4: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target4_m1_at" valueReference="420" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target4_m1_turn_rate" valueReference="421" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target4_m1_vertical_rate" valueReference="422" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target4_m1_accel" valueReference="423" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target4_m2_at" valueReference="424" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target4_m2_turn_rate" valueReference="425" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target4_m2_vertical_rate" valueReference="426" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target4_m2_accel" valueReference="427" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target4_m3_at" valueReference="428" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target4_m3_turn_rate" valueReference="429" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target4_m3_vertical_rate" valueReference="430" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target4_m3_accel" valueReference="431" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target4_m4_at" valueReference="432" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target4_m4_turn_rate" valueReference="433" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target4_m4_vertical_rate" valueReference="434" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target4_m4_accel" valueReference="435" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target4_m5_at" valueReference="436" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target4_m5_turn_rate" valueReference="437" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target4_m5_vertical_rate" valueReference="438" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target4_m5_accel" valueReference="439" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target4_m6_at" valueReference="440" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target4_m6_turn_rate" valueReference="441" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target4_m6_vertical_rate" valueReference="442" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target4_m6_accel" valueReference="443" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target4_m7_at" valueReference="444" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target4_m7_turn_rate" valueReference="445" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target4_m7_vertical_rate" valueReference="446" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target4_m7_accel" valueReference="447" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target4_m8_at" valueReference="448" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target4_m8_turn_rate" valueReference="449" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target4_m8_vertical_rate" valueReference="450" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target4_m8_accel" valueReference="451" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target5_active" valueReference="500" causality="parameter" variability="fixed" initial="exact" description="Target 5: Slot in use" start="false"/>
    <Float64 name="target5_x0" valueReference="501" causality="parameter" variability="fixed" initial="exact" description="Target 5: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target5_y0" valueReference="502" causality="parameter" variability="fixed" initial="exact" description="Target 5: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target5_z0" valueReference="503" causality="parameter" variability="fixed" initial="exact" description="Target 5: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target5_vx0" valueReference="504" causality="parameter" variability="fixed" initial="exact" description="Target 5: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target5_vy0" valueReference="505" causality="parameter" variability="fixed" initial="exact" description="Target 5: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target5_vz0" valueReference="506" causality="parameter" variability="fixed" initial="exact" description="Target 5: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target5_a" valueReference="507" causality="parameter" variability="fixed" initial="exact" description="Target 5: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target5_b" valueReference="508" causality="parameter" variability="fixed" initial="exact" description="Target 5: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target5_c" valueReference="509" causality="parameter" variability="fixed" initial="exact" description="Target 5: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target5_x" valueReference="510" causality="output" variability="continuous" description="Target 5: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target5_y" valueReference="511" causality="output" variability="continuous" description="Target 5: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target5_z" valueReference="512" causality="output" variability="continuous" description="Target 5: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target5_vx" valueReference="513" causality="output" variability="continuous" description="Target 5: Velocity east" unit="m/s"/>
    <Float64 name="target5_vy" valueReference="514" causality="output" variability="continuous" description="Target 5: Velocity north" unit="m/s"/>
    <Float64 name="target5_vz" valueReference="515" causality="output" variability="continuous" description="Target 5: Vertical velocity" unit="m/s"/>
    <Int32 name="target5_manoeuvres" valueReference="516" causality="parameter" variability="fixed" initial="exact" description="Target 5: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target5_m1_at" valueReference="520" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target5_m1_turn_rate" valueReference="521" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target5_m1_vertical_rate" valueReference="522" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target5_m1_accel" valueReference="523" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target5_m2_at" valueReference="524" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target5_m2_turn_rate" valueReference="525" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target5_m2_vertical_rate" valueReference="526" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target5_m2_accel" valueReference="527" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target5_m3_at" valueReference="528" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target5_m3_turn_rate" valueReference="529" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target5_m3_vertical_rate" valueReference="530" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target5_m3_accel" valueReference="531" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target5_m4_at" valueReference="532" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target5_m4_turn_rate" valueReference="533" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target5_m4_vertical_rate" valueReference="534" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target5_m4_accel" valueReference="535" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target5_m5_at" valueReference="536" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target5_m5_turn_rate" valueReference="537" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target5_m5_vertical_rate" valueReference="538" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target5_m5_accel" valueReference="539" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target5_m6_at" valueReference="540" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target5_m6_turn_rate" valueReference="541" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target5_m6_vertical_rate" valueReference="542" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target5_m6_accel" valueReference="543" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target5_m7_at" valueReference="544" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target5_m7_turn_rate" valueReference="545" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target5_m7_vertical_rate" valueReference="546" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target5_m7_accel" valueReference="547" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target5_m8_at" valueReference="548" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target5_m8_turn_rate" valueReference="549" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target5_m8_vertical_rate" valueReference="550" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target5_m8_accel" valueReference="551" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target6_active" valueReference="600" causality="parameter" variability="fixed" initial="exact" description="Target 6: Slot in use" start="false"/>
    <Float64 name="target6_x0" valueReference="601" causality="parameter" variability="fixed" initial="exact" description="Target 6: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target6_y0" valueReference="602" causality="parameter" variability="fixed" initial="exact" description="Target 6: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target6_z0" valueReference="603" causality="parameter" variability="fixed" initial="exact" description="Target 6: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target6_vx0" valueReference="604" causality="parameter" variability="fixed" initial="exact" description="Target 6: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target6_vy0" valueReference="605" causality="parameter" variability="fixed" initial="exact" description="Target 6: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target6_vz0" valueReference="606" causality="parameter" variability="fixed" initial="exact" description="Target 6: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target6_a" valueReference="607" causality="parameter" variability="fixed" initial="exact" description="Target 6: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target6_b" valueReference="608" causality="parameter" variability="fixed" initial="exact" description="Target 6: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target6_c" valueReference="609" causality="parameter" variability="fixed" initial="exact" description="Target 6: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target6_x" valueReference="610" causality="output" variability="continuous" description="Target 6: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target6_y" valueReference="611" causality="output" variability="continuous" description="Target 6: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target6_z" valueReference="612" causality="output" variability="continuous" description="Target 6: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target6_vx" valueReference="613" causality="output" variability="continuous" description="Target 6: Velocity east" unit="m/s"/>
    <Float64 name="target6_vy" valueReference="614" causality="output" variability="continuous" description="Target 6: Velocity north" unit="m/s"/>
    <Float64 name="target6_vz" valueReference="615" causality="output" variability="continuous" description="Target 6: Vertical velocity" unit="m/s"/>
    <Int32 name="target6_manoeuvres" valueReference="616" causality="parameter" variability="fixed" initial="exact" description="Target 6: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target6_m1_at" valueReference="620" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target6_m1_turn_rate" valueReference="621" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target6_m1_vertical_rate" valueReference="622" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target6_m1_accel" valueReference="623" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target6_m2_at" valueReference="624" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target6_m2_turn_rate" valueReference="625" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target6_m2_vertical_rate" valueReference="626" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target6_m2_accel" valueReference="627" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target6_m3_at" valueReference="628" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target6_m3_turn_rate" valueReference="629" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target6_m3_vertical_rate" valueReference="630" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target6_m3_accel" valueReference="631" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target6_m4_at" valueReference="632" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target6_m4_turn_rate" valueReference="633" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target6_m4_vertical_rate" valueReference="634" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target6_m4_accel" valueReference="635" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target6_m5_at" valueReference="636" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target6_m5_turn_rate" valueReference="637" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target6_m5_vertical_rate" valueReference="638" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target6_m5_accel" valueReference="639" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target6_m6_at" valueReference="640" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target6_m6_turn_rate" valueReference="641" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target6_m6_vertical_rate" valueReference="642" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target6_m6_accel" valueReference="643" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target6_m7_at" valueReference="644" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target6_m7_turn_rate" valueReference="645" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target6_m7_vertical_rate" valueReference="646" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target6_m7_accel" valueReference="647" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target6_m8_at" valueReference="648" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target6_m8_turn_rate" valueReference="649" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target6_m8_vertical_rate" valueReference="650" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target6_m8_accel" valueReference="651" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target7_active" valueReference="700" causality="parameter" variability="fixed" initial="exact" description="Target 7: Slot in use" start="false"/>
    <Float64 name="target7_x0" valueReference="701" causality="parameter" variability="fixed" initial="exact" description="Target 7: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target7_y0" valueReference="702" causality="parameter" variability="fixed" initial="exact" description="Target 7: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target7_z0" valueReference="703" causality="parameter" variability="fixed" initial="exact" description="Target 7: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target7_vx0" valueReference="704" causality="parameter" variability="fixed" initial="exact" description="Target 7: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target7_vy0" valueReference="705" causality="parameter" variability="fixed" initial="exact" description="Target 7: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target7_vz0" valueReference="706" causality="parameter" variability="fixed" initial="exact" description="Target 7: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target7_a" valueReference="707" causality="parameter" variability="fixed" initial="exact" description="Target 7: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target7_b" valueReference="708" causality="parameter" variability="fixed" initial="exact" description="Target 7: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target7_c" valueReference="709" causality="parameter" variability="fixed" initial="exact" description="Target 7: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target7_x" valueReference="710" causality="output" variability="continuous" description="Target 7: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target7_y" valueReference="711" causality="output" variability="continuous" description="Target 7: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target7_z" valueReference="712" causality="output" variability="continuous" description="Target 7: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target7_vx" valueReference="713" causality="output" variability="continuous" description="Target 7: Velocity east" unit="m/s"/>
    <Float64 name="target7_vy" valueReference="714" causality="output" variability="continuous" description="Target 7: Velocity north" unit="m/s"/>
    <Float64 name="target7_vz" valueReference="715" causality="output" variability="continuous" description="Target 7: Vertical velocity" unit="m/s"/>
    <Int32 name="target7_manoeuvres" valueReference="716" causality="parameter" variability="fixed" initial="exact" description="Target 7: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target7_m1_at" valueReference="720" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target7_m1_turn_rate" valueReference="721" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target7_m1_vertical_rate" valueReference="722" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target7_m1_accel" valueReference="723" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target7_m2_at" valueReference="724" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target7_m2_turn_rate" valueReference="725" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target7_m2_vertical_rate" valueReference="726" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target7_m2_accel" valueReference="727" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target7_m3_at" valueReference="728" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target7_m3_turn_rate" valueReference="729" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target7_m3_vertical_rate" valueReference="730" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target7_m3_accel" valueReference="731" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target7_m4_at" valueReference="732" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target7_m4_turn_rate" valueReference="733" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target7_m4_vertical_rate" valueReference="734" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target7_m4_accel" valueReference="735" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target7_m5_at" valueReference="736" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target7_m5_turn_rate" valueReference="737" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target7_m5_vertical_rate" valueReference="738" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target7_m5_accel" valueReference="739" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target7_m6_at" valueReference="740" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target7_m6_turn_rate" valueReference="741" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target7_m6_vertical_rate" valueReference="742" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target7_m6_accel" valueReference="743" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target7_m7_at" valueReference="744" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target7_m7_turn_rate" valueReference="745" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target7_m7_vertical_rate" valueReference="746" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target7_m7_accel" valueReference="747" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target7_m8_at" valueReference="748" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target7_m8_turn_rate" valueReference="749" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target7_m8_vertical_rate" valueReference="750" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target7_m8_accel" valueReference="751" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target8_active" valueReference="800" causality="parameter" variability="fixed" initial="exact" description="Target 8: Slot in use" start="false"/>
    <Float64 name="target8_x0" valueReference="801" causality="parameter" variability="fixed" initial="exact" description="Target 8: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target8_y0" valueReference="802" causality="parameter" variability="fixed" initial="exact" description="Target 8: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target8_z0" valueReference="803" causality="parameter" variability="fixed" initial="exact" description="Target 8: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target8_vx0" valueReference="804" causality="parameter" variability="fixed" initial="exact" description="Target 8: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target8_vy0" valueReference="805" causality="parameter" variability="fixed" initial="exact" description="Target 8: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target8_vz0" valueReference="806" causality="parameter" variability="fixed" initial="exact" description="Target 8: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target8_a" valueReference="807" causality="parameter" variability="fixed" initial="exact" description="Target 8: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target8_b" valueReference="808" causality="parameter" variability="fixed" initial="exact" description="Target 8: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target8_c" valueReference="809" causality="parameter" variability="fixed" initial="exact" description="Target 8: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target8_x" valueReference="810" causality="output" variability="continuous" description="Target 8: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target8_y" valueReference="811" causality="output" variability="continuous" description="Target 8: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target8_z" valueReference="812" causality="output" variability="continuous" description="Target 8: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target8_vx" valueReference="813" causality="output" variability="continuous" description="Target 8: Velocity east" unit="m/s"/>
    <Float64 name="target8_vy" valueReference="814" causality="output" variability="continuous" description="Target 8: Velocity north" unit="m/s"/>
    <Float64 name="target8_vz" valueReference="815" causality="output" variability="continuous" description="Target 8: Vertical velocity" unit="m/s"/>
    <Int32 name="target8_manoeuvres" valueReference="816" causality="parameter" variability="fixed" initial="exact" description="Target 8: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target8_m1_at" valueReference="820" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target8_m1_turn_rate" valueReference="821" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target8_m1_vertical_rate" valueReference="822" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target8_m1_accel" valueReference="823" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target8_m2_at" valueReference="824" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target8_m2_turn_rate" valueReference="825" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target8_m2_vertical_rate" valueReference="826" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target8_m2_accel" valueReference="827" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target8_m3_at" valueReference="828" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target8_m3_turn_rate" valueReference="829" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target8_m3_vertical_rate" valueReference="830" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target8_m3_accel" valueReference="831" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target8_m4_at" valueReference="832" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target8_m4_turn_rate" valueReference="833" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target8_m4_vertical_rate" valueReference="834" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target8_m4_accel" valueReference="835" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target8_m5_at" valueReference="836" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target8_m5_turn_rate" valueReference="837" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target8_m5_vertical_rate" valueReference="838" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target8_m5_accel" valueReference="839" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target8_m6_at" valueReference="840" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target8_m6_turn_rate" valueReference="841" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target8_m6_vertical_rate" valueReference="842" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target8_m6_accel" valueReference="843" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target8_m7_at" valueReference="844" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target8_m7_turn_rate" valueReference="845" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target8_m7_vertical_rate" valueReference="846" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target8_m7_accel" valueReference="847" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target8_m8_at" valueReference="848" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target8_m8_turn_rate" valueReference="849" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target8_m8_vertical_rate" valueReference="850" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target8_m8_accel" valueReference="851" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target9_active" valueReference="900" causality="parameter" variability="fixed" initial="exact" description="Target 9: Slot in use" start="false"/>
    <Float64 name="target9_x0" valueReference="901" causality="parameter" variability="fixed" initial="exact" description="Target 9: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target9_y0" valueReference="902" causality="parameter" variability="fixed" initial="exact" description="Target 9: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target9_z0" valueReference="903" causality="parameter" variability="fixed" initial="exact" description="Target 9: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target9_vx0" valueReference="904" causality="parameter" variability="fixed" initial="exact" description="Target 9: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target9_vy0" valueReference="905" causality="parameter" variability="fixed" initial="exact" description="Target 9: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target9_vz0" valueReference="906" causality="parameter" variability="fixed" initial="exact" description="Target 9: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target9_a" valueReference="907" causality="parameter" variability="fixed" initial="exact" description="Target 9: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target9_b" valueReference="908" causality="parameter" variability="fixed" initial="exact" description="Target 9: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target9_c" valueReference="909" causality="parameter" variability="fixed" initial="exact" description="Target 9: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target9_x" valueReference="910" causality="output" variability="continuous" description="Target 9: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target9_y" valueReference="911" causality="output" variability="continuous" description="Target 9: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target9_z" valueReference="912" causality="output" variability="continuous" description="Target 9: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target9_vx" valueReference="913" causality="output" variability="continuous" description="Target 9: Velocity east" unit="m/s"/>
    <Float64 name="target9_vy" valueReference="914" causality="output" variability="continuous" description="Target 9: Velocity north" unit="m/s"/>
    <Float64 name="target9_vz" valueReference="915" causality="output" variability="continuous" description="Target 9: Vertical velocity" unit="m/s"/>
    <Int32 name="target9_manoeuvres" valueReference="916" causality="parameter" variability="fixed" initial="exact" description="Target 9: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target9_m1_at" valueReference="920" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target9_m1_turn_rate" valueReference="921" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target9_m1_vertical_rate" valueReference="922" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target9_m1_accel" valueReference="923" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target9_m2_at" valueReference="924" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target9_m2_turn_rate" valueReference="925" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target9_m2_vertical_rate" valueReference="926" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target9_m2_accel" valueReference="927" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target9_m3_at" valueReference="928" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target9_m3_turn_rate" valueReference="929" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target9_m3_vertical_rate" valueReference="930" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target9_m3_accel" valueReference="931" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target9_m4_at" valueReference="932" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target9_m4_turn_rate" valueReference="933" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target9_m4_vertical_rate" valueReference="934" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target9_m4_accel" valueReference="935" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target9_m5_at" valueReference="936" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target9_m5_turn_rate" valueReference="937" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target9_m5_vertical_rate" valueReference="938" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target9_m5_accel" valueReference="939" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target9_m6_at" valueReference="940" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target9_m6_turn_rate" valueReference="941" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target9_m6_vertical_rate" valueReference="942" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target9_m6_accel" valueReference="943" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target9_m7_at" valueReference="944" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target9_m7_turn_rate" valueReference="945" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target9_m7_vertical_rate" valueReference="946" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target9_m7_accel" valueReference="947" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target9_m8_at" valueReference="948" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target9_m8_turn_rate" valueReference="949" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target9_m8_vertical_rate" valueReference="950" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target9_m8_accel" valueReference="951" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target10_active" valueReference="1000" causality="parameter" variability="fixed" initial="exact" description="Target 10: Slot in use" start="false"/>
    <Float64 name="target10_x0" valueReference="1001" causality="parameter" variability="fixed" initial="exact" description="Target 10: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target10_y0" valueReference="1002" causality="parameter" variability="fixed" initial="exact" description="Target 10: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target10_z0" valueReference="1003" causality="parameter" variability="fixed" initial="exact" description="Target 10: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target10_vx0" valueReference="1004" causality="parameter" variability="fixed" initial="exact" description="Target 10: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target10_vy0" valueReference="1005" causality="parameter" variability="fixed" initial="exact" description="Target 10: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target10_vz0" valueReference="1006" causality="parameter" variability="fixed" initial="exact" description="Target 10: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target10_a" valueReference="1007" causality="parameter" variability="fixed" initial="exact" description="Target 10: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target10_b" valueReference="1008" causality="parameter" variability="fixed" initial="exact" description="Target 10: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target10_c" valueReference="1009" causality="parameter" variability="fixed" initial="exact" description="Target 10: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target10_x" valueReference="1010" causality="output" variability="continuous" description="Target 10: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target10_y" valueReference="1011" causality="output" variability="continuous" description="Target 10: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target10_z" valueReference="1012" causality="output" variability="continuous" description="Target 10: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target10_vx" valueReference="1013" causality="output" variability="continuous" description="Target 10: Velocity east" unit="m/s"/>
    <Float64 name="target10_vy" valueReference="1014" causality="output" variability="continuous" description="Target 10: Velocity north" unit="m/s"/>
    <Float64 name="target10_vz" valueReference="1015" causality="output" variability="continuous" description="Target 10: Vertical velocity" unit="m/s"/>
    <Int32 name="target10_manoeuvres" valueReference="1016" causality="parameter" variability="fixed" initial="exact" description="Target 10: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target10_m1_at" valueReference="1020" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target10_m1_turn_rate" valueReference="1021" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target10_m1_vertical_rate" valueReference="1022" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target10_m1_accel" valueReference="1023" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target10_m2_at" valueReference="1024" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target10_m2_turn_rate" valueReference="1025" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target10_m2_vertical_rate" valueReference="1026" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target10_m2_accel" valueReference="1027" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target10_m3_at" valueReference="1028" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target10_m3_turn_rate" valueReference="1029" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target10_m3_vertical_rate" valueReference="1030" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target10_m3_accel" valueReference="1031" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target10_m4_at" valueReference="1032" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target10_m4_turn_rate" valueReference="1033" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target10_m4_vertical_rate" valueReference="1034" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target10_m4_accel" valueReference="1035" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target10_m5_at" valueReference="1036" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target10_m5_turn_rate" valueReference="1037" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target10_m5_vertical_rate" valueReference="1038" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target10_m5_accel" valueReference="1039" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target10_m6_at" valueReference="1040" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target10_m6_turn_rate" valueReference="1041" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target10_m6_vertical_rate" valueReference="1042" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target10_m6_accel" valueReference="1043" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target10_m7_at" valueReference="1044" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target10_m7_turn_rate" valueReference="1045" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target10_m7_vertical_rate" valueReference="1046" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target10_m7_accel" valueReference="1047" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target10_m8_at" valueReference="1048" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target10_m8_turn_rate" valueReference="1049" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target10_m8_vertical_rate" valueReference="1050" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target10_m8_accel" valueReference="1051" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target11_active" valueReference="1100" causality="parameter" variability="fixed" initial="exact" description="Target 11: Slot in use" start="false"/>
    <Float64 name="target11_x0" valueReference="1101" causality="parameter" variability="fixed" initial="exact" description="Target 11: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target11_y0" valueReference="1102" causality="parameter" variability="fixed" initial="exact" description="Target 11: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target11_z0" valueReference="1103" causality="parameter" variability="fixed" initial="exact" description="Target 11: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target11_vx0" valueReference="1104" causality="parameter" variability="fixed" initial="exact" description="Target 11: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target11_vy0" valueReference="1105" causality="parameter" variability="fixed" initial="exact" description="Target 11: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target11_vz0" valueReference="1106" causality="parameter" variability="fixed" initial="exact" description="Target 11: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target11_a" valueReference="1107" causality="parameter" variability="fixed" initial="exact" description="Target 11: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target11_b" valueReference="1108" causality="parameter" variability="fixed" initial="exact" description="Target 11: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target11_c" valueReference="1109" causality="parameter" variability="fixed" initial="exact" description="Target 11: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target11_x" valueReference="1110" causality="output" variability="continuous" description="Target 11: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target11_y" valueReference="1111" causality="output" variability="continuous" description="Target 11: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target11_z" valueReference="1112" causality="output" variability="continuous" description="Target 11: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target11_vx" valueReference="1113" causality="output" variability="continuous" description="Target 11: Velocity east" unit="m/s"/>
    <Float64 name="target11_vy" valueReference="1114" causality="output" variability="continuous" description="Target 11: Velocity north" unit="m/s"/>
    <Float64 name="target11_vz" valueReference="1115" causality="output" variability="continuous" description="Target 11: Vertical velocity" unit="m/s"/>
    <Int32 name="target11_manoeuvres" valueReference="1116" causality="parameter" variability="fixed" initial="exact" description="Target 11: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target11_m1_at" valueReference="1120" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target11_m1_turn_rate" valueReference="1121" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target11_m1_vertical_rate" valueReference="1122" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target11_m1_accel" valueReference="1123" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target11_m2_at" valueReference="1124" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target11_m2_turn_rate" valueReference="1125" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target11_m2_vertical_rate" valueReference="1126" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target11_m2_accel" valueReference="1127" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target11_m3_at" valueReference="1128" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target11_m3_turn_rate" valueReference="1129" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target11_m3_vertical_rate" valueReference="1130" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target11_m3_accel" valueReference="1131" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target11_m4_at" valueReference="1132" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target11_m4_turn_rate" valueReference="1133" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target11_m4_vertical_rate" valueReference="1134" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target11_m4_accel" valueReference="1135" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target11_m5_at" valueReference="1136" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target11_m5_turn_rate" valueReference="1137" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target11_m5_vertical_rate" valueReference="1138" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target11_m5_accel" valueReference="1139" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target11_m6_at" valueReference="1140" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target11_m6_turn_rate" valueReference="1141" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target11_m6_vertical_rate" valueReference="1142" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target11_m6_accel" valueReference="1143" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target11_m7_at" valueReference="1144" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target11_m7_turn_rate" valueReference="1145" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target11_m7_vertical_rate" valueReference="1146" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target11_m7_accel" valueReference="1147" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target11_m8_at" valueReference="1148" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target11_m8_turn_rate" valueReference="1149" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target11_m8_vertical_rate" valueReference="1150" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target11_m8_accel" valueReference="1151" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target12_active" valueReference="1200" causality="parameter" variability="fixed" initial="exact" description="Target 12: Slot in use" start="false"/>
    <Float64 name="target12_x0" valueReference="1201" causality="parameter" variability="fixed" initial="exact" description="Target 12: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target12_y0" valueReference="1202" causality="parameter" variability="fixed" initial="exact" description="Target 12: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target12_z0" valueReference="1203" causality="parameter" variability="fixed" initial="exact" description="Target 12: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target12_vx0" valueReference="1204" causality="parameter" variability="fixed" initial="exact" description="Target 12: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target12_vy0" valueReference="1205" causality="parameter" variability="fixed" initial="exact" description="Target 12: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target12_vz0" valueReference="1206" causality="parameter" variability="fixed" initial="exact" description="Target 12: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target12_a" valueReference="1207" causality="parameter" variability="fixed" initial="exact" description="Target 12: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target12_b" valueReference="1208" causality="parameter" variability="fixed" initial="exact" description="Target 12: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target12_c" valueReference="1209" causality="parameter" variability="fixed" initial="exact" description="Target 12: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target12_x" valueReference="1210" causality="output" variability="continuous" description="Target 12: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target12_y" valueReference="1211" causality="output" variability="continuous" description="Target 12: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target12_z" valueReference="1212" causality="output" variability="continuous" description="Target 12: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target12_vx" valueReference="1213" causality="output" variability="continuous" description="Target 12: Velocity east" unit="m/s"/>
    <Float64 name="target12_vy" valueReference="1214" causality="output" variability="continuous" description="Target 12: Velocity north" unit="m/s"/>
    <Float64 name="target12_vz" valueReference="1215" causality="output" variability="continuous" description="Target 12: Vertical velocity" unit="m/s"/>
    <Int32 name="target12_manoeuvres" valueReference="1216" causality="parameter" variability="fixed" initial="exact" description="Target 12: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target12_m1_at" valueReference="1220" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target12_m1_turn_rate" valueReference="1221" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target12_m1_vertical_rate" valueReference="1222" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target12_m1_accel" valueReference="1223" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target12_m2_at" valueReference="1224" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target12_m2_turn_rate" valueReference="1225" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target12_m2_vertical_rate" valueReference="1226" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target12_m2_accel" valueReference="1227" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target12_m3_at" valueReference="1228" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target12_m3_turn_rate" valueReference="1229" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target12_m3_vertical_rate" valueReference="1230" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target12_m3_accel" valueReference="1231" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target12_m4_at" valueReference="1232" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target12_m4_turn_rate" valueReference="1233" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target12_m4_vertical_rate" valueReference="1234" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target12_m4_accel" valueReference="1235" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target12_m5_at" valueReference="1236" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target12_m5_turn_rate" valueReference="1237" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target12_m5_vertical_rate" valueReference="1238" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target12_m5_accel" valueReference="1239" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target12_m6_at" valueReference="1240" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target12_m6_turn_rate" valueReference="1241" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target12_m6_vertical_rate" valueReference="1242" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target12_m6_accel" valueReference="1243" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target12_m7_at" valueReference="1244" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target12_m7_turn_rate" valueReference="1245" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target12_m7_vertical_rate" valueReference="1246" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target12_m7_accel" valueReference="1247" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target12_m8_at" valueReference="1248" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target12_m8_turn_rate" valueReference="1249" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target12_m8_vertical_rate" valueReference="1250" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target12_m8_accel" valueReference="1251" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target13_active" valueReference="1300" causality="parameter" variability="fixed" initial="exact" description="Target 13: Slot in use" start="false"/>
    <Float64 name="target13_x0" valueReference="1301" causality="parameter" variability="fixed" initial="exact" description="Target 13: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target13_y0" valueReference="1302" causality="parameter" variability="fixed" initial="exact" description="Target 13: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target13_z0" valueReference="1303" causality="parameter" variability="fixed" initial="exact" description="Target 13: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target13_vx0" valueReference="1304" causality="parameter" variability="fixed" initial="exact" description="Target 13: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target13_vy0" valueReference="1305" causality="parameter" variability="fixed" initial="exact" description="Target 13: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target13_vz0" valueReference="1306" causality="parameter" variability="fixed" initial="exact" description="Target 13: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target13_a" valueReference="1307" causality="parameter" variability="fixed" initial="exact" description="Target 13: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target13_b" valueReference="1308" causality="parameter" variability="fixed" initial="exact" description="Target 13: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target13_c" valueReference="1309" causality="parameter" variability="fixed" initial="exact" description="Target 13: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target13_x" valueReference="1310" causality="output" variability="continuous" description="Target 13: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target13_y" valueReference="1311" causality="output" variability="continuous" description="Target 13: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target13_z" valueReference="1312" causality="output" variability="continuous" description="Target 13: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target13_vx" valueReference="1313" causality="output" variability="continuous" description="Target 13: Velocity east" unit="m/s"/>
    <Float64 name="target13_vy" valueReference="1314" causality="output" variability="continuous" description="Target 13: Velocity north" unit="m/s"/>
    <Float64 name="target13_vz" valueReference="1315" causality="output" variability="continuous" description="Target 13: Vertical velocity" unit="m/s"/>
    <Int32 name="target13_manoeuvres" valueReference="1316" causality="parameter" variability="fixed" initial="exact" description="Target 13: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target13_m1_at" valueReference="1320" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target13_m1_turn_rate" valueReference="1321" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target13_m1_vertical_rate" valueReference="1322" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target13_m1_accel" valueReference="1323" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target13_m2_at" valueReference="1324" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target13_m2_turn_rate" valueReference="1325" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target13_m2_vertical_rate" valueReference="1326" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target13_m2_accel" valueReference="1327" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target13_m3_at" valueReference="1328" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target13_m3_turn_rate" valueReference="1329" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target13_m3_vertical_rate" valueReference="1330" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target13_m3_accel" valueReference="1331" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target13_m4_at" valueReference="1332" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target13_m4_turn_rate" valueReference="1333" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target13_m4_vertical_rate" valueReference="1334" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target13_m4_accel" valueReference="1335" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target13_m5_at" valueReference="1336" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target13_m5_turn_rate" valueReference="1337" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target13_m5_vertical_rate" valueReference="1338" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target13_m5_accel" valueReference="1339" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target13_m6_at" valueReference="1340" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target13_m6_turn_rate" valueReference="1341" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target13_m6_vertical_rate" valueReference="1342" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target13_m6_accel" valueReference="1343" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target13_m7_at" valueReference="1344" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target13_m7_turn_rate" valueReference="1345" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target13_m7_vertical_rate" valueReference="1346" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target13_m7_accel" valueReference="1347" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target13_m8_at" valueReference="1348" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target13_m8_turn_rate" valueReference="1349" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target13_m8_vertical_rate" valueReference="1350" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target13_m8_accel" valueReference="1351" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target14_active" valueReference="1400" causality="parameter" variability="fixed" initial="exact" description="Target 14: Slot in use" start="false"/>
    <Float64 name="target14_x0" valueReference="1401" causality="parameter" variability="fixed" initial="exact" description="Target 14: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target14_y0" valueReference="1402" causality="parameter" variability="fixed" initial="exact" description="Target 14: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target14_z0" valueReference="1403" causality="parameter" variability="fixed" initial="exact" description="Target 14: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target14_vx0" valueReference="1404" causality="parameter" variability="fixed" initial="exact" description="Target 14: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target14_vy0" valueReference="1405" causality="parameter" variability="fixed" initial="exact" description="Target 14: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target14_vz0" valueReference="1406" causality="parameter" variability="fixed" initial="exact" description="Target 14: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target14_a" valueReference="1407" causality="parameter" variability="fixed" initial="exact" description="Target 14: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target14_b" valueReference="1408" causality="parameter" variability="fixed" initial="exact" description="Target 14: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target14_c" valueReference="1409" causality="parameter" variability="fixed" initial="exact" description="Target 14: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target14_x" valueReference="1410" causality="output" variability="continuous" description="Target 14: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target14_y" valueReference="1411" causality="output" variability="continuous" description="Target 14: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target14_z" valueReference="1412" causality="output" variability="continuous" description="Target 14: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target14_vx" valueReference="1413" causality="output" variability="continuous" description="Target 14: Velocity east" unit="m/s"/>
    <Float64 name="target14_vy" valueReference="1414" causality="output" variability="continuous" description="Target 14: Velocity north" unit="m/s"/>
    <Float64 name="target14_vz" valueReference="1415" causality="output" variability="continuous" description="Target 14: Vertical velocity" unit="m/s"/>
    <Int32 name="target14_manoeuvres" valueReference="1416" causality="parameter" variability="fixed" initial="exact" description="Target 14: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target14_m1_at" valueReference="1420" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target14_m1_turn_rate" valueReference="1421" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target14_m1_vertical_rate" valueReference="1422" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target14_m1_accel" valueReference="1423" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target14_m2_at" valueReference="1424" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target14_m2_turn_rate" valueReference="1425" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target14_m2_vertical_rate" valueReference="1426" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target14_m2_accel" valueReference="1427" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target14_m3_at" valueReference="1428" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target14_m3_turn_rate" valueReference="1429" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target14_m3_vertical_rate" valueReference="1430" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target14_m3_accel" valueReference="1431" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target14_m4_at" valueReference="1432" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target14_m4_turn_rate" valueReference="1433" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target14_m4_vertical_rate" valueReference="1434" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target14_m4_accel" valueReference="1435" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target14_m5_at" valueReference="1436" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target14_m5_turn_rate" valueReference="1437" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target14_m5_vertical_rate" valueReference="1438" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target14_m5_accel" valueReference="1439" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target14_m6_at" valueReference="1440" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target14_m6_turn_rate" valueReference="1441" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target14_m6_vertical_rate" valueReference="1442" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target14_m6_accel" valueReference="1443" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target14_m7_at" valueReference="1444" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target14_m7_turn_rate" valueReference="1445" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target14_m7_vertical_rate" valueReference="1446" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target14_m7_accel" valueReference="1447" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target14_m8_at" valueReference="1448" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target14_m8_turn_rate" valueReference="1449" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target14_m8_vertical_rate" valueReference="1450" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target14_m8_accel" valueReference="1451" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target15_active" valueReference="1500" causality="parameter" variability="fixed" initial="exact" description="Target 15: Slot in use" start="false"/>
    <Float64 name="target15_x0" valueReference="1501" causality="parameter" variability="fixed" initial="exact" description="Target 15: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target15_y0" valueReference="1502" causality="parameter" variability="fixed" initial="exact" description="Target 15: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target15_z0" valueReference="1503" causality="parameter" variability="fixed" initial="exact" description="Target 15: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target15_vx0" valueReference="1504" causality="parameter" variability="fixed" initial="exact" description="Target 15: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target15_vy0" valueReference="1505" causality="parameter" variability="fixed" initial="exact" description="Target 15: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target15_vz0" valueReference="1506" causality="parameter" variability="fixed" initial="exact" description="Target 15: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target15_a" valueReference="1507" causality="parameter" variability="fixed" initial="exact" description="Target 15: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target15_b" valueReference="1508" causality="parameter" variability="fixed" initial="exact" description="Target 15: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target15_c" valueReference="1509" causality="parameter" variability="fixed" initial="exact" description="Target 15: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target15_x" valueReference="1510" causality="output" variability="continuous" description="Target 15: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target15_y" valueReference="1511" causality="output" variability="continuous" description="Target 15: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target15_z" valueReference="1512" causality="output" variability="continuous" description="Target 15: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target15_vx" valueReference="1513" causality="output" variability="continuous" description="Target 15: Velocity east" unit="m/s"/>
    <Float64 name="target15_vy" valueReference="1514" causality="output" variability="continuous" description="Target 15: Velocity north" unit="m/s"/>
    <Float64 name="target15_vz" valueReference="1515" causality="output" variability="continuous" description="Target 15: Vertical velocity" unit="m/s"/>
    <Int32 name="target15_manoeuvres" valueReference="1516" causality="parameter" variability="fixed" initial="exact" description="Target 15: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target15_m1_at" valueReference="1520" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target15_m1_turn_rate" valueReference="1521" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target15_m1_vertical_rate" valueReference="1522" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target15_m1_accel" valueReference="1523" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target15_m2_at" valueReference="1524" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target15_m2_turn_rate" valueReference="1525" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target15_m2_vertical_rate" valueReference="1526" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target15_m2_accel" valueReference="1527" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target15_m3_at" valueReference="1528" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target15_m3_turn_rate" valueReference="1529" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target15_m3_vertical_rate" valueReference="1530" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target15_m3_accel" valueReference="1531" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target15_m4_at" valueReference="1532" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target15_m4_turn_rate" valueReference="1533" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target15_m4_vertical_rate" valueReference="1534" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target15_m4_accel" valueReference="1535" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target15_m5_at" valueReference="1536" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target15_m5_turn_rate" valueReference="1537" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target15_m5_vertical_rate" valueReference="1538" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target15_m5_accel" valueReference="1539" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target15_m6_at" valueReference="1540" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target15_m6_turn_rate" valueReference="1541" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target15_m6_vertical_rate" valueReference="1542" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target15_m6_accel" valueReference="1543" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target15_m7_at" valueReference="1544" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target15_m7_turn_rate" valueReference="1545" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target15_m7_vertical_rate" valueReference="1546" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target15_m7_accel" valueReference="1547" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target15_m8_at" valueReference="1548" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target15_m8_turn_rate" valueReference="1549" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target15_m8_vertical_rate" valueReference="1550" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target15_m8_accel" valueReference="1551" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Boolean name="target16_active" valueReference="1600" causality="parameter" variability="fixed" initial="exact" description="Target 16: Slot in use" start="false"/>
    <Float64 name="target16_x0" valueReference="1601" causality="parameter" variability="fixed" initial="exact" description="Target 16: Position east at the start time" unit="m" start="0.0"/>
    <Float64 name="target16_y0" valueReference="1602" causality="parameter" variability="fixed" initial="exact" description="Target 16: Position north at the start time" unit="m" start="0.0"/>
    <Float64 name="target16_z0" valueReference="1603" causality="parameter" variability="fixed" initial="exact" description="Target 16: Altitude at the start time" unit="m" start="0.0"/>
    <Float64 name="target16_vx0" valueReference="1604" causality="parameter" variability="fixed" initial="exact" description="Target 16: Velocity east (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target16_vy0" valueReference="1605" causality="parameter" variability="fixed" initial="exact" description="Target 16: Velocity north (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target16_vz0" valueReference="1606" causality="parameter" variability="fixed" initial="exact" description="Target 16: Vertical velocity (constant)" unit="m/s" start="0.0"/>
    <Float64 name="target16_a" valueReference="1607" causality="parameter" variability="fixed" initial="exact" description="Target 16: Ellipsoid semi-axis along x" unit="m" start="1000.0"/>
    <Float64 name="target16_b" valueReference="1608" causality="parameter" variability="fixed" initial="exact" description="Target 16: Ellipsoid semi-axis along y" unit="m" start="1000.0"/>
    <Float64 name="target16_c" valueReference="1609" causality="parameter" variability="fixed" initial="exact" description="Target 16: Ellipsoid semi-axis along z" unit="m" start="1000.0"/>
    <Float64 name="target16_x" valueReference="1610" causality="output" variability="continuous" description="Target 16: Position east, x0 + vx0 (t - t_start)" unit="m"/>
    <Float64 name="target16_y" valueReference="1611" causality="output" variability="continuous" description="Target 16: Position north, y0 + vy0 (t - t_start)" unit="m"/>
    <Float64 name="target16_z" valueReference="1612" causality="output" variability="continuous" description="Target 16: Altitude, z0 + vz0 (t - t_start)" unit="m"/>
    <Float64 name="target16_vx" valueReference="1613" causality="output" variability="continuous" description="Target 16: Velocity east" unit="m/s"/>
    <Float64 name="target16_vy" valueReference="1614" causality="output" variability="continuous" description="Target 16: Velocity north" unit="m/s"/>
    <Float64 name="target16_vz" valueReference="1615" causality="output" variability="continuous" description="Target 16: Vertical velocity" unit="m/s"/>
    <Int32 name="target16_manoeuvres" valueReference="1616" causality="parameter" variability="fixed" initial="exact" description="Target 16: manoeuvres in use (0..8); 0 flies at constant velocity" start="0"/>
    <Float64 name="target16_m1_at" valueReference="1620" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target16_m1_turn_rate" valueReference="1621" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 1: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target16_m1_vertical_rate" valueReference="1622" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 1: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target16_m1_accel" valueReference="1623" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 1: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target16_m2_at" valueReference="1624" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target16_m2_turn_rate" valueReference="1625" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 2: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target16_m2_vertical_rate" valueReference="1626" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 2: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target16_m2_accel" valueReference="1627" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 2: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target16_m3_at" valueReference="1628" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target16_m3_turn_rate" valueReference="1629" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 3: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target16_m3_vertical_rate" valueReference="1630" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 3: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target16_m3_accel" valueReference="1631" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 3: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target16_m4_at" valueReference="1632" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target16_m4_turn_rate" valueReference="1633" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 4: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target16_m4_vertical_rate" valueReference="1634" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 4: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target16_m4_accel" valueReference="1635" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 4: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target16_m5_at" valueReference="1636" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target16_m5_turn_rate" valueReference="1637" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 5: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target16_m5_vertical_rate" valueReference="1638" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 5: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target16_m5_accel" valueReference="1639" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 5: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target16_m6_at" valueReference="1640" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target16_m6_turn_rate" valueReference="1641" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 6: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target16_m6_vertical_rate" valueReference="1642" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 6: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target16_m6_accel" valueReference="1643" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 6: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target16_m7_at" valueReference="1644" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target16_m7_turn_rate" valueReference="1645" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 7: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target16_m7_vertical_rate" valueReference="1646" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 7: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target16_m7_accel" valueReference="1647" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 7: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
    <Float64 name="target16_m8_at" valueReference="1648" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's" unit="s" start="0.0"/>
    <Float64 name="target16_m8_turn_rate" valueReference="1649" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 8: turn rate of the course, counter-clockwise seen from above" unit="rad/s" start="0.0"/>
    <Float64 name="target16_m8_vertical_rate" valueReference="1650" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 8: vertical speed (up)" unit="m/s" start="0.0"/>
    <Float64 name="target16_m8_accel" valueReference="1651" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 8: horizontal acceleration along the course" unit="m/s2" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="110" dependencies=""/>
    <Output valueReference="111" dependencies=""/>
    <Output valueReference="112" dependencies=""/>
    <Output valueReference="113" dependencies=""/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="210" dependencies=""/>
    <Output valueReference="211" dependencies=""/>
    <Output valueReference="212" dependencies=""/>
    <Output valueReference="213" dependencies=""/>
    <Output valueReference="214" dependencies=""/>
    <Output valueReference="215" dependencies=""/>
    <Output valueReference="310" dependencies=""/>
    <Output valueReference="311" dependencies=""/>
    <Output valueReference="312" dependencies=""/>
    <Output valueReference="313" dependencies=""/>
    <Output valueReference="314" dependencies=""/>
    <Output valueReference="315" dependencies=""/>
    <Output valueReference="410" dependencies=""/>
    <Output valueReference="411" dependencies=""/>
    <Output valueReference="412" dependencies=""/>
    <Output valueReference="413" dependencies=""/>
    <Output valueReference="414" dependencies=""/>
    <Output valueReference="415" dependencies=""/>
    <Output valueReference="510" dependencies=""/>
    <Output valueReference="511" dependencies=""/>
    <Output valueReference="512" dependencies=""/>
    <Output valueReference="513" dependencies=""/>
    <Output valueReference="514" dependencies=""/>
    <Output valueReference="515" dependencies=""/>
    <Output valueReference="610" dependencies=""/>
    <Output valueReference="611" dependencies=""/>
    <Output valueReference="612" dependencies=""/>
    <Output valueReference="613" dependencies=""/>
    <Output valueReference="614" dependencies=""/>
    <Output valueReference="615" dependencies=""/>
    <Output valueReference="710" dependencies=""/>
    <Output valueReference="711" dependencies=""/>
    <Output valueReference="712" dependencies=""/>
    <Output valueReference="713" dependencies=""/>
    <Output valueReference="714" dependencies=""/>
    <Output valueReference="715" dependencies=""/>
    <Output valueReference="810" dependencies=""/>
    <Output valueReference="811" dependencies=""/>
    <Output valueReference="812" dependencies=""/>
    <Output valueReference="813" dependencies=""/>
    <Output valueReference="814" dependencies=""/>
    <Output valueReference="815" dependencies=""/>
    <Output valueReference="910" dependencies=""/>
    <Output valueReference="911" dependencies=""/>
    <Output valueReference="912" dependencies=""/>
    <Output valueReference="913" dependencies=""/>
    <Output valueReference="914" dependencies=""/>
    <Output valueReference="915" dependencies=""/>
    <Output valueReference="1010" dependencies=""/>
    <Output valueReference="1011" dependencies=""/>
    <Output valueReference="1012" dependencies=""/>
    <Output valueReference="1013" dependencies=""/>
    <Output valueReference="1014" dependencies=""/>
    <Output valueReference="1015" dependencies=""/>
    <Output valueReference="1110" dependencies=""/>
    <Output valueReference="1111" dependencies=""/>
    <Output valueReference="1112" dependencies=""/>
    <Output valueReference="1113" dependencies=""/>
    <Output valueReference="1114" dependencies=""/>
    <Output valueReference="1115" dependencies=""/>
    <Output valueReference="1210" dependencies=""/>
    <Output valueReference="1211" dependencies=""/>
    <Output valueReference="1212" dependencies=""/>
    <Output valueReference="1213" dependencies=""/>
    <Output valueReference="1214" dependencies=""/>
    <Output valueReference="1215" dependencies=""/>
    <Output valueReference="1310" dependencies=""/>
    <Output valueReference="1311" dependencies=""/>
    <Output valueReference="1312" dependencies=""/>
    <Output valueReference="1313" dependencies=""/>
    <Output valueReference="1314" dependencies=""/>
    <Output valueReference="1315" dependencies=""/>
    <Output valueReference="1410" dependencies=""/>
    <Output valueReference="1411" dependencies=""/>
    <Output valueReference="1412" dependencies=""/>
    <Output valueReference="1413" dependencies=""/>
    <Output valueReference="1414" dependencies=""/>
    <Output valueReference="1415" dependencies=""/>
    <Output valueReference="1510" dependencies=""/>
    <Output valueReference="1511" dependencies=""/>
    <Output valueReference="1512" dependencies=""/>
    <Output valueReference="1513" dependencies=""/>
    <Output valueReference="1514" dependencies=""/>
    <Output valueReference="1515" dependencies=""/>
    <Output valueReference="1610" dependencies=""/>
    <Output valueReference="1611" dependencies=""/>
    <Output valueReference="1612" dependencies=""/>
    <Output valueReference="1613" dependencies=""/>
    <Output valueReference="1614" dependencies=""/>
    <Output valueReference="1615" dependencies=""/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="310"/>
    <InitialUnknown valueReference="311"/>
    <InitialUnknown valueReference="312"/>
    <InitialUnknown valueReference="313"/>
    <InitialUnknown valueReference="314"/>
    <InitialUnknown valueReference="315"/>
    <InitialUnknown valueReference="410"/>
    <InitialUnknown valueReference="411"/>
    <InitialUnknown valueReference="412"/>
    <InitialUnknown valueReference="413"/>
    <InitialUnknown valueReference="414"/>
    <InitialUnknown valueReference="415"/>
    <InitialUnknown valueReference="510"/>
    <InitialUnknown valueReference="511"/>
    <InitialUnknown valueReference="512"/>
    <InitialUnknown valueReference="513"/>
    <InitialUnknown valueReference="514"/>
    <InitialUnknown valueReference="515"/>
    <InitialUnknown valueReference="610"/>
    <InitialUnknown valueReference="611"/>
    <InitialUnknown valueReference="612"/>
    <InitialUnknown valueReference="613"/>
    <InitialUnknown valueReference="614"/>
    <InitialUnknown valueReference="615"/>
    <InitialUnknown valueReference="710"/>
    <InitialUnknown valueReference="711"/>
    <InitialUnknown valueReference="712"/>
    <InitialUnknown valueReference="713"/>
    <InitialUnknown valueReference="714"/>
    <InitialUnknown valueReference="715"/>
    <InitialUnknown valueReference="810"/>
    <InitialUnknown valueReference="811"/>
    <InitialUnknown valueReference="812"/>
    <InitialUnknown valueReference="813"/>
    <InitialUnknown valueReference="814"/>
    <InitialUnknown valueReference="815"/>
    <InitialUnknown valueReference="910"/>
    <InitialUnknown valueReference="911"/>
    <InitialUnknown valueReference="912"/>
    <InitialUnknown valueReference="913"/>
    <InitialUnknown valueReference="914"/>
    <InitialUnknown valueReference="915"/>
    <InitialUnknown valueReference="1010"/>
    <InitialUnknown valueReference="1011"/>
    <InitialUnknown valueReference="1012"/>
    <InitialUnknown valueReference="1013"/>
    <InitialUnknown valueReference="1014"/>
    <InitialUnknown valueReference="1015"/>
    <InitialUnknown valueReference="1110"/>
    <InitialUnknown valueReference="1111"/>
    <InitialUnknown valueReference="1112"/>
    <InitialUnknown valueReference="1113"/>
    <InitialUnknown valueReference="1114"/>
    <InitialUnknown valueReference="1115"/>
    <InitialUnknown valueReference="1210"/>
    <InitialUnknown valueReference="1211"/>
    <InitialUnknown valueReference="1212"/>
    <InitialUnknown valueReference="1213"/>
    <InitialUnknown valueReference="1214"/>
    <InitialUnknown valueReference="1215"/>
    <InitialUnknown valueReference="1310"/>
    <InitialUnknown valueReference="1311"/>
    <InitialUnknown valueReference="1312"/>
    <InitialUnknown valueReference="1313"/>
    <InitialUnknown valueReference="1314"/>
    <InitialUnknown valueReference="1315"/>
    <InitialUnknown valueReference="1410"/>
    <InitialUnknown valueReference="1411"/>
    <InitialUnknown valueReference="1412"/>
    <InitialUnknown valueReference="1413"/>
    <InitialUnknown valueReference="1414"/>
    <InitialUnknown valueReference="1415"/>
    <InitialUnknown valueReference="1510"/>
    <InitialUnknown valueReference="1511"/>
    <InitialUnknown valueReference="1512"/>
    <InitialUnknown valueReference="1513"/>
    <InitialUnknown valueReference="1514"/>
    <InitialUnknown valueReference="1515"/>
    <InitialUnknown valueReference="1610"/>
    <InitialUnknown valueReference="1611"/>
    <InitialUnknown valueReference="1612"/>
    <InitialUnknown valueReference="1613"/>
    <InitialUnknown valueReference="1614"/>
    <InitialUnknown valueReference="1615"/>
  </ModelStructure>
</fmiModelDescription>
