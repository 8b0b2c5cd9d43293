<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="UAVPlant" guid="@INSTANTIATION_TOKEN@"
  description="Own UAV (constant-speed point mass, coordinated turn, first-order bank and pitch lags) and 16 targets, at constant velocity or manoeuvring, with ellipsoidal protection regions"
  generationTool="uav-cosim plant.xmlgen" variableNamingConvention="flat"
  version="1">
  <CoSimulation modelIdentifier="UAVPlant" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <!-- 1 -->
    <ScalarVariable name="phi_com" valueReference="1" causality="input" variability="continuous" description="Commanded bank angle (clamped to +-phi_clamp)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="theta_com" valueReference="2" causality="input" variability="continuous" description="Commanded flight-path angle, positive up">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="V" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Own speed (constant)">
      <Real unit="m/s" start="187.14967272212903"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="tau_phi" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Bank lag time constant">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="tau_theta" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Flight-path angle lag time constant">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="g" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration">
      <Real unit="m/s2" start="9.80665"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="x0" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="Initial position east">
      <Real unit="m" start="10000.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="y0" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="Initial position north">
      <Real unit="m" start="20000.0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="z0" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="Initial altitude (z up)">
      <Real unit="m" start="7000.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="psi0" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="Initial heading from +x, counter-clockwise">
      <Real unit="rad" displayUnit="deg" start="-2.0647376957144776"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="theta0" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="Initial flight-path angle, positive up">
      <Real unit="rad" displayUnit="deg" start="-0.6617285012162889"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="phi0" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="Initial bank angle">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="max_substep" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="Largest RK4 sub-step inside doStep">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="phi_clamp" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="Bank limit, in (0, pi/2)">
      <Real unit="rad" displayUnit="deg" start="1.4835298641951802"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="ownship_active" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="Simulate the own UAV; when false it is frozen and its outputs are zero">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="x" valueReference="30" causality="output" variability="continuous" description="Position east">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="y" valueReference="31" causality="output" variability="continuous" description="Position north">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="z" valueReference="32" causality="output" variability="continuous" description="Altitude (z up)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="vx" valueReference="33" causality="output" variability="continuous" description="Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="vy" valueReference="34" causality="output" variability="continuous" description="Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="vz" valueReference="35" causality="output" variability="continuous" description="Vertical velocity (up)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="psi" valueReference="36" causality="output" variability="continuous" description="Heading from +x, counter-clockwise, wrapped to (-pi, pi]">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="theta" valueReference="37" causality="output" variability="continuous" description="Flight-path angle, positive up">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="phi" valueReference="38" causality="output" variability="continuous" description="Bank angle">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="V_H" valueReference="39" causality="output" variability="continuous" description="Horizontal speed V cos(theta)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="target1_active" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Target 1: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="target1_x0" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Target 1: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="target1_y0" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Target 1: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="target1_z0" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Target 1: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="target1_vx0" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Target 1: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="target1_vy0" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Target 1: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="target1_vz0" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Target 1: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="target1_a" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Target 1: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="target1_b" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="Target 1: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="target1_c" valueReference="109" causality="parameter" variability="fixed" initial="exact" description="Target 1: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="target1_x" valueReference="110" causality="output" variability="continuous" description="Target 1: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="target1_y" valueReference="111" causality="output" variability="continuous" description="Target 1: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="target1_z" valueReference="112" causality="output" variability="continuous" description="Target 1: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="target1_vx" valueReference="113" causality="output" variability="continuous" description="Target 1: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="target1_vy" valueReference="114" causality="output" variability="continuous" description="Target 1: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="target1_vz" valueReference="115" causality="output" variability="continuous" description="Target 1: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="target1_manoeuvres" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="Target 1: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="target1_m1_at" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="target1_m1_turn_rate" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="target1_m1_vertical_rate" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="target1_m1_accel" valueReference="123" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="target1_m2_at" valueReference="124" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="target1_m2_turn_rate" valueReference="125" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="target1_m2_vertical_rate" valueReference="126" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="target1_m2_accel" valueReference="127" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="target1_m3_at" valueReference="128" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="target1_m3_turn_rate" valueReference="129" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="target1_m3_vertical_rate" valueReference="130" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="target1_m3_accel" valueReference="131" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="target1_m4_at" valueReference="132" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="target1_m4_turn_rate" valueReference="133" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="target1_m4_vertical_rate" valueReference="134" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="target1_m4_accel" valueReference="135" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="target1_m5_at" valueReference="136" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="target1_m5_turn_rate" valueReference="137" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="target1_m5_vertical_rate" valueReference="138" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="target1_m5_accel" valueReference="139" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="target1_m6_at" valueReference="140" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="target1_m6_turn_rate" valueReference="141" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="target1_m6_vertical_rate" valueReference="142" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="target1_m6_accel" valueReference="143" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="target1_m7_at" valueReference="144" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="target1_m7_turn_rate" valueReference="145" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="target1_m7_vertical_rate" valueReference="146" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="target1_m7_accel" valueReference="147" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="target1_m8_at" valueReference="148" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="target1_m8_turn_rate" valueReference="149" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="target1_m8_vertical_rate" valueReference="150" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="target1_m8_accel" valueReference="151" causality="parameter" variability="fixed" initial="exact" description="Target 1, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="target2_active" valueReference="200" causality="parameter" variability="fixed" initial="exact" description="Target 2: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="target2_x0" valueReference="201" causality="parameter" variability="fixed" initial="exact" description="Target 2: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="target2_y0" valueReference="202" causality="parameter" variability="fixed" initial="exact" description="Target 2: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="target2_z0" valueReference="203" causality="parameter" variability="fixed" initial="exact" description="Target 2: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="target2_vx0" valueReference="204" causality="parameter" variability="fixed" initial="exact" description="Target 2: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="target2_vy0" valueReference="205" causality="parameter" variability="fixed" initial="exact" description="Target 2: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="target2_vz0" valueReference="206" causality="parameter" variability="fixed" initial="exact" description="Target 2: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="target2_a" valueReference="207" causality="parameter" variability="fixed" initial="exact" description="Target 2: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="target2_b" valueReference="208" causality="parameter" variability="fixed" initial="exact" description="Target 2: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="target2_c" valueReference="209" causality="parameter" variability="fixed" initial="exact" description="Target 2: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="target2_x" valueReference="210" causality="output" variability="continuous" description="Target 2: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="target2_y" valueReference="211" causality="output" variability="continuous" description="Target 2: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="target2_z" valueReference="212" causality="output" variability="continuous" description="Target 2: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="target2_vx" valueReference="213" causality="output" variability="continuous" description="Target 2: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="target2_vy" valueReference="214" causality="output" variability="continuous" description="Target 2: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="target2_vz" valueReference="215" causality="output" variability="continuous" description="Target 2: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="target2_manoeuvres" valueReference="216" causality="parameter" variability="fixed" initial="exact" description="Target 2: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="target2_m1_at" valueReference="220" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="target2_m1_turn_rate" valueReference="221" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="target2_m1_vertical_rate" valueReference="222" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="target2_m1_accel" valueReference="223" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="target2_m2_at" valueReference="224" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="target2_m2_turn_rate" valueReference="225" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="target2_m2_vertical_rate" valueReference="226" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="target2_m2_accel" valueReference="227" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="target2_m3_at" valueReference="228" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="target2_m3_turn_rate" valueReference="229" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="target2_m3_vertical_rate" valueReference="230" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="target2_m3_accel" valueReference="231" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="target2_m4_at" valueReference="232" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="target2_m4_turn_rate" valueReference="233" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="target2_m4_vertical_rate" valueReference="234" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="target2_m4_accel" valueReference="235" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="target2_m5_at" valueReference="236" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="target2_m5_turn_rate" valueReference="237" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="target2_m5_vertical_rate" valueReference="238" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="target2_m5_accel" valueReference="239" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="target2_m6_at" valueReference="240" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="target2_m6_turn_rate" valueReference="241" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="target2_m6_vertical_rate" valueReference="242" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="target2_m6_accel" valueReference="243" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="target2_m7_at" valueReference="244" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="target2_m7_turn_rate" valueReference="245" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="target2_m7_vertical_rate" valueReference="246" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="target2_m7_accel" valueReference="247" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="target2_m8_at" valueReference="248" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="target2_m8_turn_rate" valueReference="249" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="target2_m8_vertical_rate" valueReference="250" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="target2_m8_accel" valueReference="251" causality="parameter" variability="fixed" initial="exact" description="Target 2, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="target3_active" valueReference="300" causality="parameter" variability="fixed" initial="exact" description="Target 3: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="target3_x0" valueReference="301" causality="parameter" variability="fixed" initial="exact" description="Target 3: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="target3_y0" valueReference="302" causality="parameter" variability="fixed" initial="exact" description="Target 3: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="target3_z0" valueReference="303" causality="parameter" variability="fixed" initial="exact" description="Target 3: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="target3_vx0" valueReference="304" causality="parameter" variability="fixed" initial="exact" description="Target 3: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="target3_vy0" valueReference="305" causality="parameter" variability="fixed" initial="exact" description="Target 3: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="target3_vz0" valueReference="306" causality="parameter" variability="fixed" initial="exact" description="Target 3: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="target3_a" valueReference="307" causality="parameter" variability="fixed" initial="exact" description="Target 3: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="target3_b" valueReference="308" causality="parameter" variability="fixed" initial="exact" description="Target 3: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="target3_c" valueReference="309" causality="parameter" variability="fixed" initial="exact" description="Target 3: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="target3_x" valueReference="310" causality="output" variability="continuous" description="Target 3: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="target3_y" valueReference="311" causality="output" variability="continuous" description="Target 3: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="target3_z" valueReference="312" causality="output" variability="continuous" description="Target 3: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="target3_vx" valueReference="313" causality="output" variability="continuous" description="Target 3: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="target3_vy" valueReference="314" causality="output" variability="continuous" description="Target 3: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="target3_vz" valueReference="315" causality="output" variability="continuous" description="Target 3: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="target3_manoeuvres" valueReference="316" causality="parameter" variability="fixed" initial="exact" description="Target 3: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="target3_m1_at" valueReference="320" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="target3_m1_turn_rate" valueReference="321" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="target3_m1_vertical_rate" valueReference="322" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="target3_m1_accel" valueReference="323" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="target3_m2_at" valueReference="324" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="target3_m2_turn_rate" valueReference="325" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="target3_m2_vertical_rate" valueReference="326" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="target3_m2_accel" valueReference="327" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="target3_m3_at" valueReference="328" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="target3_m3_turn_rate" valueReference="329" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="target3_m3_vertical_rate" valueReference="330" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="target3_m3_accel" valueReference="331" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="target3_m4_at" valueReference="332" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="target3_m4_turn_rate" valueReference="333" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="target3_m4_vertical_rate" valueReference="334" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="target3_m4_accel" valueReference="335" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="target3_m5_at" valueReference="336" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="target3_m5_turn_rate" valueReference="337" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="target3_m5_vertical_rate" valueReference="338" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="target3_m5_accel" valueReference="339" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="target3_m6_at" valueReference="340" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="target3_m6_turn_rate" valueReference="341" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="target3_m6_vertical_rate" valueReference="342" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="target3_m6_accel" valueReference="343" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="target3_m7_at" valueReference="344" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="target3_m7_turn_rate" valueReference="345" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="target3_m7_vertical_rate" valueReference="346" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="target3_m7_accel" valueReference="347" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="target3_m8_at" valueReference="348" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="target3_m8_turn_rate" valueReference="349" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="target3_m8_vertical_rate" valueReference="350" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="target3_m8_accel" valueReference="351" causality="parameter" variability="fixed" initial="exact" description="Target 3, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="target4_active" valueReference="400" causality="parameter" variability="fixed" initial="exact" description="Target 4: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="target4_x0" valueReference="401" causality="parameter" variability="fixed" initial="exact" description="Target 4: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="target4_y0" valueReference="402" causality="parameter" variability="fixed" initial="exact" description="Target 4: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="target4_z0" valueReference="403" causality="parameter" variability="fixed" initial="exact" description="Target 4: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="target4_vx0" valueReference="404" causality="parameter" variability="fixed" initial="exact" description="Target 4: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="target4_vy0" valueReference="405" causality="parameter" variability="fixed" initial="exact" description="Target 4: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="target4_vz0" valueReference="406" causality="parameter" variability="fixed" initial="exact" description="Target 4: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="target4_a" valueReference="407" causality="parameter" variability="fixed" initial="exact" description="Target 4: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="target4_b" valueReference="408" causality="parameter" variability="fixed" initial="exact" description="Target 4: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="target4_c" valueReference="409" causality="parameter" variability="fixed" initial="exact" description="Target 4: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="target4_x" valueReference="410" causality="output" variability="continuous" description="Target 4: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="target4_y" valueReference="411" causality="output" variability="continuous" description="Target 4: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="target4_z" valueReference="412" causality="output" variability="continuous" description="Target 4: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="target4_vx" valueReference="413" causality="output" variability="continuous" description="Target 4: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="target4_vy" valueReference="414" causality="output" variability="continuous" description="Target 4: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="target4_vz" valueReference="415" causality="output" variability="continuous" description="Target 4: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="target4_manoeuvres" valueReference="416" causality="parameter" variability="fixed" initial="exact" description="Target 4: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="target4_m1_at" valueReference="420" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="target4_m1_turn_rate" valueReference="421" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="target4_m1_vertical_rate" valueReference="422" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="target4_m1_accel" valueReference="423" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="target4_m2_at" valueReference="424" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="target4_m2_turn_rate" valueReference="425" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="target4_m2_vertical_rate" valueReference="426" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="target4_m2_accel" valueReference="427" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="target4_m3_at" valueReference="428" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="target4_m3_turn_rate" valueReference="429" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="target4_m3_vertical_rate" valueReference="430" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="target4_m3_accel" valueReference="431" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="target4_m4_at" valueReference="432" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="target4_m4_turn_rate" valueReference="433" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="target4_m4_vertical_rate" valueReference="434" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="target4_m4_accel" valueReference="435" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="target4_m5_at" valueReference="436" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="target4_m5_turn_rate" valueReference="437" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="target4_m5_vertical_rate" valueReference="438" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="target4_m5_accel" valueReference="439" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="target4_m6_at" valueReference="440" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="target4_m6_turn_rate" valueReference="441" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="target4_m6_vertical_rate" valueReference="442" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="target4_m6_accel" valueReference="443" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="target4_m7_at" valueReference="444" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="target4_m7_turn_rate" valueReference="445" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="target4_m7_vertical_rate" valueReference="446" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="target4_m7_accel" valueReference="447" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="target4_m8_at" valueReference="448" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="target4_m8_turn_rate" valueReference="449" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="target4_m8_vertical_rate" valueReference="450" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="target4_m8_accel" valueReference="451" causality="parameter" variability="fixed" initial="exact" description="Target 4, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="target5_active" valueReference="500" causality="parameter" variability="fixed" initial="exact" description="Target 5: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="target5_x0" valueReference="501" causality="parameter" variability="fixed" initial="exact" description="Target 5: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="target5_y0" valueReference="502" causality="parameter" variability="fixed" initial="exact" description="Target 5: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="target5_z0" valueReference="503" causality="parameter" variability="fixed" initial="exact" description="Target 5: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="target5_vx0" valueReference="504" causality="parameter" variability="fixed" initial="exact" description="Target 5: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="target5_vy0" valueReference="505" causality="parameter" variability="fixed" initial="exact" description="Target 5: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="target5_vz0" valueReference="506" causality="parameter" variability="fixed" initial="exact" description="Target 5: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="target5_a" valueReference="507" causality="parameter" variability="fixed" initial="exact" description="Target 5: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="target5_b" valueReference="508" causality="parameter" variability="fixed" initial="exact" description="Target 5: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="target5_c" valueReference="509" causality="parameter" variability="fixed" initial="exact" description="Target 5: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="target5_x" valueReference="510" causality="output" variability="continuous" description="Target 5: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="target5_y" valueReference="511" causality="output" variability="continuous" description="Target 5: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="target5_z" valueReference="512" causality="output" variability="continuous" description="Target 5: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="target5_vx" valueReference="513" causality="output" variability="continuous" description="Target 5: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="target5_vy" valueReference="514" causality="output" variability="continuous" description="Target 5: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="target5_vz" valueReference="515" causality="output" variability="continuous" description="Target 5: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="target5_manoeuvres" valueReference="516" causality="parameter" variability="fixed" initial="exact" description="Target 5: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="target5_m1_at" valueReference="520" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="target5_m1_turn_rate" valueReference="521" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="target5_m1_vertical_rate" valueReference="522" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="target5_m1_accel" valueReference="523" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="target5_m2_at" valueReference="524" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="target5_m2_turn_rate" valueReference="525" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="target5_m2_vertical_rate" valueReference="526" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="target5_m2_accel" valueReference="527" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="target5_m3_at" valueReference="528" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="target5_m3_turn_rate" valueReference="529" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="target5_m3_vertical_rate" valueReference="530" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="target5_m3_accel" valueReference="531" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="target5_m4_at" valueReference="532" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="target5_m4_turn_rate" valueReference="533" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="target5_m4_vertical_rate" valueReference="534" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="target5_m4_accel" valueReference="535" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="target5_m5_at" valueReference="536" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="target5_m5_turn_rate" valueReference="537" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="target5_m5_vertical_rate" valueReference="538" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="target5_m5_accel" valueReference="539" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="target5_m6_at" valueReference="540" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="target5_m6_turn_rate" valueReference="541" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="target5_m6_vertical_rate" valueReference="542" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="target5_m6_accel" valueReference="543" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="target5_m7_at" valueReference="544" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="target5_m7_turn_rate" valueReference="545" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="target5_m7_vertical_rate" valueReference="546" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="target5_m7_accel" valueReference="547" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="target5_m8_at" valueReference="548" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="target5_m8_turn_rate" valueReference="549" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="target5_m8_vertical_rate" valueReference="550" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="target5_m8_accel" valueReference="551" causality="parameter" variability="fixed" initial="exact" description="Target 5, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="target6_active" valueReference="600" causality="parameter" variability="fixed" initial="exact" description="Target 6: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="target6_x0" valueReference="601" causality="parameter" variability="fixed" initial="exact" description="Target 6: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="target6_y0" valueReference="602" causality="parameter" variability="fixed" initial="exact" description="Target 6: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="target6_z0" valueReference="603" causality="parameter" variability="fixed" initial="exact" description="Target 6: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="target6_vx0" valueReference="604" causality="parameter" variability="fixed" initial="exact" description="Target 6: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="target6_vy0" valueReference="605" causality="parameter" variability="fixed" initial="exact" description="Target 6: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="target6_vz0" valueReference="606" causality="parameter" variability="fixed" initial="exact" description="Target 6: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="target6_a" valueReference="607" causality="parameter" variability="fixed" initial="exact" description="Target 6: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="target6_b" valueReference="608" causality="parameter" variability="fixed" initial="exact" description="Target 6: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="target6_c" valueReference="609" causality="parameter" variability="fixed" initial="exact" description="Target 6: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="target6_x" valueReference="610" causality="output" variability="continuous" description="Target 6: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="target6_y" valueReference="611" causality="output" variability="continuous" description="Target 6: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="target6_z" valueReference="612" causality="output" variability="continuous" description="Target 6: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="target6_vx" valueReference="613" causality="output" variability="continuous" description="Target 6: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="target6_vy" valueReference="614" causality="output" variability="continuous" description="Target 6: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="target6_vz" valueReference="615" causality="output" variability="continuous" description="Target 6: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="target6_manoeuvres" valueReference="616" causality="parameter" variability="fixed" initial="exact" description="Target 6: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="target6_m1_at" valueReference="620" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="target6_m1_turn_rate" valueReference="621" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="target6_m1_vertical_rate" valueReference="622" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="target6_m1_accel" valueReference="623" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="target6_m2_at" valueReference="624" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="target6_m2_turn_rate" valueReference="625" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="target6_m2_vertical_rate" valueReference="626" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="target6_m2_accel" valueReference="627" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="target6_m3_at" valueReference="628" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="target6_m3_turn_rate" valueReference="629" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="target6_m3_vertical_rate" valueReference="630" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="target6_m3_accel" valueReference="631" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="target6_m4_at" valueReference="632" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="target6_m4_turn_rate" valueReference="633" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="target6_m4_vertical_rate" valueReference="634" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="target6_m4_accel" valueReference="635" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="target6_m5_at" valueReference="636" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="target6_m5_turn_rate" valueReference="637" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="target6_m5_vertical_rate" valueReference="638" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="target6_m5_accel" valueReference="639" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="target6_m6_at" valueReference="640" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="target6_m6_turn_rate" valueReference="641" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="target6_m6_vertical_rate" valueReference="642" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="target6_m6_accel" valueReference="643" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="target6_m7_at" valueReference="644" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="target6_m7_turn_rate" valueReference="645" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="target6_m7_vertical_rate" valueReference="646" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="target6_m7_accel" valueReference="647" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="target6_m8_at" valueReference="648" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="target6_m8_turn_rate" valueReference="649" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="target6_m8_vertical_rate" valueReference="650" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="target6_m8_accel" valueReference="651" causality="parameter" variability="fixed" initial="exact" description="Target 6, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="target7_active" valueReference="700" causality="parameter" variability="fixed" initial="exact" description="Target 7: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="target7_x0" valueReference="701" causality="parameter" variability="fixed" initial="exact" description="Target 7: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="target7_y0" valueReference="702" causality="parameter" variability="fixed" initial="exact" description="Target 7: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="target7_z0" valueReference="703" causality="parameter" variability="fixed" initial="exact" description="Target 7: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="target7_vx0" valueReference="704" causality="parameter" variability="fixed" initial="exact" description="Target 7: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="target7_vy0" valueReference="705" causality="parameter" variability="fixed" initial="exact" description="Target 7: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="target7_vz0" valueReference="706" causality="parameter" variability="fixed" initial="exact" description="Target 7: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="target7_a" valueReference="707" causality="parameter" variability="fixed" initial="exact" description="Target 7: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="target7_b" valueReference="708" causality="parameter" variability="fixed" initial="exact" description="Target 7: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="target7_c" valueReference="709" causality="parameter" variability="fixed" initial="exact" description="Target 7: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="target7_x" valueReference="710" causality="output" variability="continuous" description="Target 7: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="target7_y" valueReference="711" causality="output" variability="continuous" description="Target 7: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="target7_z" valueReference="712" causality="output" variability="continuous" description="Target 7: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="target7_vx" valueReference="713" causality="output" variability="continuous" description="Target 7: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="target7_vy" valueReference="714" causality="output" variability="continuous" description="Target 7: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="target7_vz" valueReference="715" causality="output" variability="continuous" description="Target 7: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="target7_manoeuvres" valueReference="716" causality="parameter" variability="fixed" initial="exact" description="Target 7: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="target7_m1_at" valueReference="720" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="target7_m1_turn_rate" valueReference="721" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="target7_m1_vertical_rate" valueReference="722" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="target7_m1_accel" valueReference="723" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="target7_m2_at" valueReference="724" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="target7_m2_turn_rate" valueReference="725" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="target7_m2_vertical_rate" valueReference="726" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="target7_m2_accel" valueReference="727" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="target7_m3_at" valueReference="728" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="target7_m3_turn_rate" valueReference="729" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="target7_m3_vertical_rate" valueReference="730" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="target7_m3_accel" valueReference="731" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="target7_m4_at" valueReference="732" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="target7_m4_turn_rate" valueReference="733" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="target7_m4_vertical_rate" valueReference="734" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="target7_m4_accel" valueReference="735" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="target7_m5_at" valueReference="736" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="target7_m5_turn_rate" valueReference="737" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="target7_m5_vertical_rate" valueReference="738" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="target7_m5_accel" valueReference="739" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="target7_m6_at" valueReference="740" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="target7_m6_turn_rate" valueReference="741" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="target7_m6_vertical_rate" valueReference="742" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="target7_m6_accel" valueReference="743" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="target7_m7_at" valueReference="744" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="target7_m7_turn_rate" valueReference="745" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="target7_m7_vertical_rate" valueReference="746" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="target7_m7_accel" valueReference="747" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="target7_m8_at" valueReference="748" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="target7_m8_turn_rate" valueReference="749" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="target7_m8_vertical_rate" valueReference="750" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="target7_m8_accel" valueReference="751" causality="parameter" variability="fixed" initial="exact" description="Target 7, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="target8_active" valueReference="800" causality="parameter" variability="fixed" initial="exact" description="Target 8: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="target8_x0" valueReference="801" causality="parameter" variability="fixed" initial="exact" description="Target 8: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="target8_y0" valueReference="802" causality="parameter" variability="fixed" initial="exact" description="Target 8: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="target8_z0" valueReference="803" causality="parameter" variability="fixed" initial="exact" description="Target 8: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="target8_vx0" valueReference="804" causality="parameter" variability="fixed" initial="exact" description="Target 8: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="target8_vy0" valueReference="805" causality="parameter" variability="fixed" initial="exact" description="Target 8: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="target8_vz0" valueReference="806" causality="parameter" variability="fixed" initial="exact" description="Target 8: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="target8_a" valueReference="807" causality="parameter" variability="fixed" initial="exact" description="Target 8: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="target8_b" valueReference="808" causality="parameter" variability="fixed" initial="exact" description="Target 8: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="target8_c" valueReference="809" causality="parameter" variability="fixed" initial="exact" description="Target 8: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="target8_x" valueReference="810" causality="output" variability="continuous" description="Target 8: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 380 -->
    <ScalarVariable name="target8_y" valueReference="811" causality="output" variability="continuous" description="Target 8: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 381 -->
    <ScalarVariable name="target8_z" valueReference="812" causality="output" variability="continuous" description="Target 8: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 382 -->
    <ScalarVariable name="target8_vx" valueReference="813" causality="output" variability="continuous" description="Target 8: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 383 -->
    <ScalarVariable name="target8_vy" valueReference="814" causality="output" variability="continuous" description="Target 8: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 384 -->
    <ScalarVariable name="target8_vz" valueReference="815" causality="output" variability="continuous" description="Target 8: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 385 -->
    <ScalarVariable name="target8_manoeuvres" valueReference="816" causality="parameter" variability="fixed" initial="exact" description="Target 8: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 386 -->
    <ScalarVariable name="target8_m1_at" valueReference="820" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 387 -->
    <ScalarVariable name="target8_m1_turn_rate" valueReference="821" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 388 -->
    <ScalarVariable name="target8_m1_vertical_rate" valueReference="822" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 389 -->
    <ScalarVariable name="target8_m1_accel" valueReference="823" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 390 -->
    <ScalarVariable name="target8_m2_at" valueReference="824" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 391 -->
    <ScalarVariable name="target8_m2_turn_rate" valueReference="825" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 392 -->
    <ScalarVariable name="target8_m2_vertical_rate" valueReference="826" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 393 -->
    <ScalarVariable name="target8_m2_accel" valueReference="827" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 394 -->
    <ScalarVariable name="target8_m3_at" valueReference="828" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 395 -->
    <ScalarVariable name="target8_m3_turn_rate" valueReference="829" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 396 -->
    <ScalarVariable name="target8_m3_vertical_rate" valueReference="830" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 397 -->
    <ScalarVariable name="target8_m3_accel" valueReference="831" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 398 -->
    <ScalarVariable name="target8_m4_at" valueReference="832" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 399 -->
    <ScalarVariable name="target8_m4_turn_rate" valueReference="833" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 400 -->
    <ScalarVariable name="target8_m4_vertical_rate" valueReference="834" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 401 -->
    <ScalarVariable name="target8_m4_accel" valueReference="835" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 402 -->
    <ScalarVariable name="target8_m5_at" valueReference="836" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 403 -->
    <ScalarVariable name="target8_m5_turn_rate" valueReference="837" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 404 -->
    <ScalarVariable name="target8_m5_vertical_rate" valueReference="838" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 405 -->
    <ScalarVariable name="target8_m5_accel" valueReference="839" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 406 -->
    <ScalarVariable name="target8_m6_at" valueReference="840" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 407 -->
    <ScalarVariable name="target8_m6_turn_rate" valueReference="841" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 408 -->
    <ScalarVariable name="target8_m6_vertical_rate" valueReference="842" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 409 -->
    <ScalarVariable name="target8_m6_accel" valueReference="843" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 410 -->
    <ScalarVariable name="target8_m7_at" valueReference="844" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 411 -->
    <ScalarVariable name="target8_m7_turn_rate" valueReference="845" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 412 -->
    <ScalarVariable name="target8_m7_vertical_rate" valueReference="846" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 413 -->
    <ScalarVariable name="target8_m7_accel" valueReference="847" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 414 -->
    <ScalarVariable name="target8_m8_at" valueReference="848" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 415 -->
    <ScalarVariable name="target8_m8_turn_rate" valueReference="849" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 416 -->
    <ScalarVariable name="target8_m8_vertical_rate" valueReference="850" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 417 -->
    <ScalarVariable name="target8_m8_accel" valueReference="851" causality="parameter" variability="fixed" initial="exact" description="Target 8, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 418 -->
    <ScalarVariable name="target9_active" valueReference="900" causality="parameter" variability="fixed" initial="exact" description="Target 9: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 419 -->
    <ScalarVariable name="target9_x0" valueReference="901" causality="parameter" variability="fixed" initial="exact" description="Target 9: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 420 -->
    <ScalarVariable name="target9_y0" valueReference="902" causality="parameter" variability="fixed" initial="exact" description="Target 9: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 421 -->
    <ScalarVariable name="target9_z0" valueReference="903" causality="parameter" variability="fixed" initial="exact" description="Target 9: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 422 -->
    <ScalarVariable name="target9_vx0" valueReference="904" causality="parameter" variability="fixed" initial="exact" description="Target 9: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 423 -->
    <ScalarVariable name="target9_vy0" valueReference="905" causality="parameter" variability="fixed" initial="exact" description="Target 9: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 424 -->
    <ScalarVariable name="target9_vz0" valueReference="906" causality="parameter" variability="fixed" initial="exact" description="Target 9: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 425 -->
    <ScalarVariable name="target9_a" valueReference="907" causality="parameter" variability="fixed" initial="exact" description="Target 9: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 426 -->
    <ScalarVariable name="target9_b" valueReference="908" causality="parameter" variability="fixed" initial="exact" description="Target 9: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 427 -->
    <ScalarVariable name="target9_c" valueReference="909" causality="parameter" variability="fixed" initial="exact" description="Target 9: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 428 -->
    <ScalarVariable name="target9_x" valueReference="910" causality="output" variability="continuous" description="Target 9: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 429 -->
    <ScalarVariable name="target9_y" valueReference="911" causality="output" variability="continuous" description="Target 9: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 430 -->
    <ScalarVariable name="target9_z" valueReference="912" causality="output" variability="continuous" description="Target 9: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 431 -->
    <ScalarVariable name="target9_vx" valueReference="913" causality="output" variability="continuous" description="Target 9: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 432 -->
    <ScalarVariable name="target9_vy" valueReference="914" causality="output" variability="continuous" description="Target 9: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 433 -->
    <ScalarVariable name="target9_vz" valueReference="915" causality="output" variability="continuous" description="Target 9: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 434 -->
    <ScalarVariable name="target9_manoeuvres" valueReference="916" causality="parameter" variability="fixed" initial="exact" description="Target 9: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 435 -->
    <ScalarVariable name="target9_m1_at" valueReference="920" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 436 -->
    <ScalarVariable name="target9_m1_turn_rate" valueReference="921" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 437 -->
    <ScalarVariable name="target9_m1_vertical_rate" valueReference="922" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 438 -->
    <ScalarVariable name="target9_m1_accel" valueReference="923" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 439 -->
    <ScalarVariable name="target9_m2_at" valueReference="924" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 440 -->
    <ScalarVariable name="target9_m2_turn_rate" valueReference="925" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 441 -->
    <ScalarVariable name="target9_m2_vertical_rate" valueReference="926" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 442 -->
    <ScalarVariable name="target9_m2_accel" valueReference="927" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 443 -->
    <ScalarVariable name="target9_m3_at" valueReference="928" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 444 -->
    <ScalarVariable name="target9_m3_turn_rate" valueReference="929" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 445 -->
    <ScalarVariable name="target9_m3_vertical_rate" valueReference="930" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 446 -->
    <ScalarVariable name="target9_m3_accel" valueReference="931" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 447 -->
    <ScalarVariable name="target9_m4_at" valueReference="932" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 448 -->
    <ScalarVariable name="target9_m4_turn_rate" valueReference="933" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 449 -->
    <ScalarVariable name="target9_m4_vertical_rate" valueReference="934" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 450 -->
    <ScalarVariable name="target9_m4_accel" valueReference="935" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 451 -->
    <ScalarVariable name="target9_m5_at" valueReference="936" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 452 -->
    <ScalarVariable name="target9_m5_turn_rate" valueReference="937" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 453 -->
    <ScalarVariable name="target9_m5_vertical_rate" valueReference="938" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 454 -->
    <ScalarVariable name="target9_m5_accel" valueReference="939" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 455 -->
    <ScalarVariable name="target9_m6_at" valueReference="940" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 456 -->
    <ScalarVariable name="target9_m6_turn_rate" valueReference="941" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 457 -->
    <ScalarVariable name="target9_m6_vertical_rate" valueReference="942" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 458 -->
    <ScalarVariable name="target9_m6_accel" valueReference="943" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 459 -->
    <ScalarVariable name="target9_m7_at" valueReference="944" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 460 -->
    <ScalarVariable name="target9_m7_turn_rate" valueReference="945" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 461 -->
    <ScalarVariable name="target9_m7_vertical_rate" valueReference="946" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 462 -->
    <ScalarVariable name="target9_m7_accel" valueReference="947" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 463 -->
    <ScalarVariable name="target9_m8_at" valueReference="948" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 464 -->
    <ScalarVariable name="target9_m8_turn_rate" valueReference="949" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 465 -->
    <ScalarVariable name="target9_m8_vertical_rate" valueReference="950" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 466 -->
    <ScalarVariable name="target9_m8_accel" valueReference="951" causality="parameter" variability="fixed" initial="exact" description="Target 9, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 467 -->
    <ScalarVariable name="target10_active" valueReference="1000" causality="parameter" variability="fixed" initial="exact" description="Target 10: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 468 -->
    <ScalarVariable name="target10_x0" valueReference="1001" causality="parameter" variability="fixed" initial="exact" description="Target 10: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 469 -->
    <ScalarVariable name="target10_y0" valueReference="1002" causality="parameter" variability="fixed" initial="exact" description="Target 10: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 470 -->
    <ScalarVariable name="target10_z0" valueReference="1003" causality="parameter" variability="fixed" initial="exact" description="Target 10: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 471 -->
    <ScalarVariable name="target10_vx0" valueReference="1004" causality="parameter" variability="fixed" initial="exact" description="Target 10: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 472 -->
    <ScalarVariable name="target10_vy0" valueReference="1005" causality="parameter" variability="fixed" initial="exact" description="Target 10: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 473 -->
    <ScalarVariable name="target10_vz0" valueReference="1006" causality="parameter" variability="fixed" initial="exact" description="Target 10: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 474 -->
    <ScalarVariable name="target10_a" valueReference="1007" causality="parameter" variability="fixed" initial="exact" description="Target 10: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 475 -->
    <ScalarVariable name="target10_b" valueReference="1008" causality="parameter" variability="fixed" initial="exact" description="Target 10: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 476 -->
    <ScalarVariable name="target10_c" valueReference="1009" causality="parameter" variability="fixed" initial="exact" description="Target 10: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 477 -->
    <ScalarVariable name="target10_x" valueReference="1010" causality="output" variability="continuous" description="Target 10: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 478 -->
    <ScalarVariable name="target10_y" valueReference="1011" causality="output" variability="continuous" description="Target 10: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 479 -->
    <ScalarVariable name="target10_z" valueReference="1012" causality="output" variability="continuous" description="Target 10: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 480 -->
    <ScalarVariable name="target10_vx" valueReference="1013" causality="output" variability="continuous" description="Target 10: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 481 -->
    <ScalarVariable name="target10_vy" valueReference="1014" causality="output" variability="continuous" description="Target 10: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 482 -->
    <ScalarVariable name="target10_vz" valueReference="1015" causality="output" variability="continuous" description="Target 10: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 483 -->
    <ScalarVariable name="target10_manoeuvres" valueReference="1016" causality="parameter" variability="fixed" initial="exact" description="Target 10: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 484 -->
    <ScalarVariable name="target10_m1_at" valueReference="1020" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 485 -->
    <ScalarVariable name="target10_m1_turn_rate" valueReference="1021" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 486 -->
    <ScalarVariable name="target10_m1_vertical_rate" valueReference="1022" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 487 -->
    <ScalarVariable name="target10_m1_accel" valueReference="1023" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 488 -->
    <ScalarVariable name="target10_m2_at" valueReference="1024" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 489 -->
    <ScalarVariable name="target10_m2_turn_rate" valueReference="1025" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 490 -->
    <ScalarVariable name="target10_m2_vertical_rate" valueReference="1026" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 491 -->
    <ScalarVariable name="target10_m2_accel" valueReference="1027" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 492 -->
    <ScalarVariable name="target10_m3_at" valueReference="1028" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 493 -->
    <ScalarVariable name="target10_m3_turn_rate" valueReference="1029" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 494 -->
    <ScalarVariable name="target10_m3_vertical_rate" valueReference="1030" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 495 -->
    <ScalarVariable name="target10_m3_accel" valueReference="1031" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 496 -->
    <ScalarVariable name="target10_m4_at" valueReference="1032" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 497 -->
    <ScalarVariable name="target10_m4_turn_rate" valueReference="1033" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 498 -->
    <ScalarVariable name="target10_m4_vertical_rate" valueReference="1034" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 499 -->
    <ScalarVariable name="target10_m4_accel" valueReference="1035" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 500 -->
    <ScalarVariable name="target10_m5_at" valueReference="1036" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 501 -->
    <ScalarVariable name="target10_m5_turn_rate" valueReference="1037" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 502 -->
    <ScalarVariable name="target10_m5_vertical_rate" valueReference="1038" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 503 -->
    <ScalarVariable name="target10_m5_accel" valueReference="1039" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 504 -->
    <ScalarVariable name="target10_m6_at" valueReference="1040" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 505 -->
    <ScalarVariable name="target10_m6_turn_rate" valueReference="1041" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 506 -->
    <ScalarVariable name="target10_m6_vertical_rate" valueReference="1042" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 507 -->
    <ScalarVariable name="target10_m6_accel" valueReference="1043" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 508 -->
    <ScalarVariable name="target10_m7_at" valueReference="1044" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 509 -->
    <ScalarVariable name="target10_m7_turn_rate" valueReference="1045" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 510 -->
    <ScalarVariable name="target10_m7_vertical_rate" valueReference="1046" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 511 -->
    <ScalarVariable name="target10_m7_accel" valueReference="1047" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 512 -->
    <ScalarVariable name="target10_m8_at" valueReference="1048" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 513 -->
    <ScalarVariable name="target10_m8_turn_rate" valueReference="1049" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 514 -->
    <ScalarVariable name="target10_m8_vertical_rate" valueReference="1050" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 515 -->
    <ScalarVariable name="target10_m8_accel" valueReference="1051" causality="parameter" variability="fixed" initial="exact" description="Target 10, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 516 -->
    <ScalarVariable name="target11_active" valueReference="1100" causality="parameter" variability="fixed" initial="exact" description="Target 11: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 517 -->
    <ScalarVariable name="target11_x0" valueReference="1101" causality="parameter" variability="fixed" initial="exact" description="Target 11: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 518 -->
    <ScalarVariable name="target11_y0" valueReference="1102" causality="parameter" variability="fixed" initial="exact" description="Target 11: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 519 -->
    <ScalarVariable name="target11_z0" valueReference="1103" causality="parameter" variability="fixed" initial="exact" description="Target 11: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 520 -->
    <ScalarVariable name="target11_vx0" valueReference="1104" causality="parameter" variability="fixed" initial="exact" description="Target 11: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 521 -->
    <ScalarVariable name="target11_vy0" valueReference="1105" causality="parameter" variability="fixed" initial="exact" description="Target 11: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 522 -->
    <ScalarVariable name="target11_vz0" valueReference="1106" causality="parameter" variability="fixed" initial="exact" description="Target 11: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 523 -->
    <ScalarVariable name="target11_a" valueReference="1107" causality="parameter" variability="fixed" initial="exact" description="Target 11: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 524 -->
    <ScalarVariable name="target11_b" valueReference="1108" causality="parameter" variability="fixed" initial="exact" description="Target 11: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 525 -->
    <ScalarVariable name="target11_c" valueReference="1109" causality="parameter" variability="fixed" initial="exact" description="Target 11: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 526 -->
    <ScalarVariable name="target11_x" valueReference="1110" causality="output" variability="continuous" description="Target 11: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 527 -->
    <ScalarVariable name="target11_y" valueReference="1111" causality="output" variability="continuous" description="Target 11: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 528 -->
    <ScalarVariable name="target11_z" valueReference="1112" causality="output" variability="continuous" description="Target 11: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 529 -->
    <ScalarVariable name="target11_vx" valueReference="1113" causality="output" variability="continuous" description="Target 11: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 530 -->
    <ScalarVariable name="target11_vy" valueReference="1114" causality="output" variability="continuous" description="Target 11: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 531 -->
    <ScalarVariable name="target11_vz" valueReference="1115" causality="output" variability="continuous" description="Target 11: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 532 -->
    <ScalarVariable name="target11_manoeuvres" valueReference="1116" causality="parameter" variability="fixed" initial="exact" description="Target 11: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 533 -->
    <ScalarVariable name="target11_m1_at" valueReference="1120" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 534 -->
    <ScalarVariable name="target11_m1_turn_rate" valueReference="1121" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 535 -->
    <ScalarVariable name="target11_m1_vertical_rate" valueReference="1122" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 536 -->
    <ScalarVariable name="target11_m1_accel" valueReference="1123" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 537 -->
    <ScalarVariable name="target11_m2_at" valueReference="1124" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 538 -->
    <ScalarVariable name="target11_m2_turn_rate" valueReference="1125" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 539 -->
    <ScalarVariable name="target11_m2_vertical_rate" valueReference="1126" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 540 -->
    <ScalarVariable name="target11_m2_accel" valueReference="1127" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 541 -->
    <ScalarVariable name="target11_m3_at" valueReference="1128" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 542 -->
    <ScalarVariable name="target11_m3_turn_rate" valueReference="1129" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 543 -->
    <ScalarVariable name="target11_m3_vertical_rate" valueReference="1130" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 544 -->
    <ScalarVariable name="target11_m3_accel" valueReference="1131" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 545 -->
    <ScalarVariable name="target11_m4_at" valueReference="1132" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 546 -->
    <ScalarVariable name="target11_m4_turn_rate" valueReference="1133" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 547 -->
    <ScalarVariable name="target11_m4_vertical_rate" valueReference="1134" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 548 -->
    <ScalarVariable name="target11_m4_accel" valueReference="1135" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 549 -->
    <ScalarVariable name="target11_m5_at" valueReference="1136" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 550 -->
    <ScalarVariable name="target11_m5_turn_rate" valueReference="1137" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 551 -->
    <ScalarVariable name="target11_m5_vertical_rate" valueReference="1138" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 552 -->
    <ScalarVariable name="target11_m5_accel" valueReference="1139" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 553 -->
    <ScalarVariable name="target11_m6_at" valueReference="1140" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 554 -->
    <ScalarVariable name="target11_m6_turn_rate" valueReference="1141" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 555 -->
    <ScalarVariable name="target11_m6_vertical_rate" valueReference="1142" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 556 -->
    <ScalarVariable name="target11_m6_accel" valueReference="1143" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 557 -->
    <ScalarVariable name="target11_m7_at" valueReference="1144" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 558 -->
    <ScalarVariable name="target11_m7_turn_rate" valueReference="1145" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 559 -->
    <ScalarVariable name="target11_m7_vertical_rate" valueReference="1146" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 560 -->
    <ScalarVariable name="target11_m7_accel" valueReference="1147" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 561 -->
    <ScalarVariable name="target11_m8_at" valueReference="1148" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 562 -->
    <ScalarVariable name="target11_m8_turn_rate" valueReference="1149" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 563 -->
    <ScalarVariable name="target11_m8_vertical_rate" valueReference="1150" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 564 -->
    <ScalarVariable name="target11_m8_accel" valueReference="1151" causality="parameter" variability="fixed" initial="exact" description="Target 11, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 565 -->
    <ScalarVariable name="target12_active" valueReference="1200" causality="parameter" variability="fixed" initial="exact" description="Target 12: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 566 -->
    <ScalarVariable name="target12_x0" valueReference="1201" causality="parameter" variability="fixed" initial="exact" description="Target 12: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 567 -->
    <ScalarVariable name="target12_y0" valueReference="1202" causality="parameter" variability="fixed" initial="exact" description="Target 12: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 568 -->
    <ScalarVariable name="target12_z0" valueReference="1203" causality="parameter" variability="fixed" initial="exact" description="Target 12: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 569 -->
    <ScalarVariable name="target12_vx0" valueReference="1204" causality="parameter" variability="fixed" initial="exact" description="Target 12: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 570 -->
    <ScalarVariable name="target12_vy0" valueReference="1205" causality="parameter" variability="fixed" initial="exact" description="Target 12: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 571 -->
    <ScalarVariable name="target12_vz0" valueReference="1206" causality="parameter" variability="fixed" initial="exact" description="Target 12: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 572 -->
    <ScalarVariable name="target12_a" valueReference="1207" causality="parameter" variability="fixed" initial="exact" description="Target 12: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 573 -->
    <ScalarVariable name="target12_b" valueReference="1208" causality="parameter" variability="fixed" initial="exact" description="Target 12: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 574 -->
    <ScalarVariable name="target12_c" valueReference="1209" causality="parameter" variability="fixed" initial="exact" description="Target 12: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 575 -->
    <ScalarVariable name="target12_x" valueReference="1210" causality="output" variability="continuous" description="Target 12: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 576 -->
    <ScalarVariable name="target12_y" valueReference="1211" causality="output" variability="continuous" description="Target 12: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 577 -->
    <ScalarVariable name="target12_z" valueReference="1212" causality="output" variability="continuous" description="Target 12: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 578 -->
    <ScalarVariable name="target12_vx" valueReference="1213" causality="output" variability="continuous" description="Target 12: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 579 -->
    <ScalarVariable name="target12_vy" valueReference="1214" causality="output" variability="continuous" description="Target 12: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 580 -->
    <ScalarVariable name="target12_vz" valueReference="1215" causality="output" variability="continuous" description="Target 12: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 581 -->
    <ScalarVariable name="target12_manoeuvres" valueReference="1216" causality="parameter" variability="fixed" initial="exact" description="Target 12: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 582 -->
    <ScalarVariable name="target12_m1_at" valueReference="1220" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 583 -->
    <ScalarVariable name="target12_m1_turn_rate" valueReference="1221" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 584 -->
    <ScalarVariable name="target12_m1_vertical_rate" valueReference="1222" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 585 -->
    <ScalarVariable name="target12_m1_accel" valueReference="1223" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 586 -->
    <ScalarVariable name="target12_m2_at" valueReference="1224" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 587 -->
    <ScalarVariable name="target12_m2_turn_rate" valueReference="1225" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 588 -->
    <ScalarVariable name="target12_m2_vertical_rate" valueReference="1226" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 589 -->
    <ScalarVariable name="target12_m2_accel" valueReference="1227" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 590 -->
    <ScalarVariable name="target12_m3_at" valueReference="1228" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 591 -->
    <ScalarVariable name="target12_m3_turn_rate" valueReference="1229" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 592 -->
    <ScalarVariable name="target12_m3_vertical_rate" valueReference="1230" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 593 -->
    <ScalarVariable name="target12_m3_accel" valueReference="1231" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 594 -->
    <ScalarVariable name="target12_m4_at" valueReference="1232" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 595 -->
    <ScalarVariable name="target12_m4_turn_rate" valueReference="1233" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 596 -->
    <ScalarVariable name="target12_m4_vertical_rate" valueReference="1234" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 597 -->
    <ScalarVariable name="target12_m4_accel" valueReference="1235" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 598 -->
    <ScalarVariable name="target12_m5_at" valueReference="1236" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 599 -->
    <ScalarVariable name="target12_m5_turn_rate" valueReference="1237" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 600 -->
    <ScalarVariable name="target12_m5_vertical_rate" valueReference="1238" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 601 -->
    <ScalarVariable name="target12_m5_accel" valueReference="1239" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 602 -->
    <ScalarVariable name="target12_m6_at" valueReference="1240" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 603 -->
    <ScalarVariable name="target12_m6_turn_rate" valueReference="1241" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 604 -->
    <ScalarVariable name="target12_m6_vertical_rate" valueReference="1242" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 605 -->
    <ScalarVariable name="target12_m6_accel" valueReference="1243" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 606 -->
    <ScalarVariable name="target12_m7_at" valueReference="1244" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 607 -->
    <ScalarVariable name="target12_m7_turn_rate" valueReference="1245" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 608 -->
    <ScalarVariable name="target12_m7_vertical_rate" valueReference="1246" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 609 -->
    <ScalarVariable name="target12_m7_accel" valueReference="1247" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 610 -->
    <ScalarVariable name="target12_m8_at" valueReference="1248" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 611 -->
    <ScalarVariable name="target12_m8_turn_rate" valueReference="1249" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 612 -->
    <ScalarVariable name="target12_m8_vertical_rate" valueReference="1250" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 613 -->
    <ScalarVariable name="target12_m8_accel" valueReference="1251" causality="parameter" variability="fixed" initial="exact" description="Target 12, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 614 -->
    <ScalarVariable name="target13_active" valueReference="1300" causality="parameter" variability="fixed" initial="exact" description="Target 13: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 615 -->
    <ScalarVariable name="target13_x0" valueReference="1301" causality="parameter" variability="fixed" initial="exact" description="Target 13: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 616 -->
    <ScalarVariable name="target13_y0" valueReference="1302" causality="parameter" variability="fixed" initial="exact" description="Target 13: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 617 -->
    <ScalarVariable name="target13_z0" valueReference="1303" causality="parameter" variability="fixed" initial="exact" description="Target 13: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 618 -->
    <ScalarVariable name="target13_vx0" valueReference="1304" causality="parameter" variability="fixed" initial="exact" description="Target 13: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 619 -->
    <ScalarVariable name="target13_vy0" valueReference="1305" causality="parameter" variability="fixed" initial="exact" description="Target 13: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 620 -->
    <ScalarVariable name="target13_vz0" valueReference="1306" causality="parameter" variability="fixed" initial="exact" description="Target 13: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 621 -->
    <ScalarVariable name="target13_a" valueReference="1307" causality="parameter" variability="fixed" initial="exact" description="Target 13: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 622 -->
    <ScalarVariable name="target13_b" valueReference="1308" causality="parameter" variability="fixed" initial="exact" description="Target 13: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 623 -->
    <ScalarVariable name="target13_c" valueReference="1309" causality="parameter" variability="fixed" initial="exact" description="Target 13: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 624 -->
    <ScalarVariable name="target13_x" valueReference="1310" causality="output" variability="continuous" description="Target 13: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 625 -->
    <ScalarVariable name="target13_y" valueReference="1311" causality="output" variability="continuous" description="Target 13: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 626 -->
    <ScalarVariable name="target13_z" valueReference="1312" causality="output" variability="continuous" description="Target 13: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 627 -->
    <ScalarVariable name="target13_vx" valueReference="1313" causality="output" variability="continuous" description="Target 13: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 628 -->
    <ScalarVariable name="target13_vy" valueReference="1314" causality="output" variability="continuous" description="Target 13: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 629 -->
    <ScalarVariable name="target13_vz" valueReference="1315" causality="output" variability="continuous" description="Target 13: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 630 -->
    <ScalarVariable name="target13_manoeuvres" valueReference="1316" causality="parameter" variability="fixed" initial="exact" description="Target 13: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 631 -->
    <ScalarVariable name="target13_m1_at" valueReference="1320" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 632 -->
    <ScalarVariable name="target13_m1_turn_rate" valueReference="1321" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 633 -->
    <ScalarVariable name="target13_m1_vertical_rate" valueReference="1322" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 634 -->
    <ScalarVariable name="target13_m1_accel" valueReference="1323" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 635 -->
    <ScalarVariable name="target13_m2_at" valueReference="1324" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 636 -->
    <ScalarVariable name="target13_m2_turn_rate" valueReference="1325" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 637 -->
    <ScalarVariable name="target13_m2_vertical_rate" valueReference="1326" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 638 -->
    <ScalarVariable name="target13_m2_accel" valueReference="1327" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 639 -->
    <ScalarVariable name="target13_m3_at" valueReference="1328" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 640 -->
    <ScalarVariable name="target13_m3_turn_rate" valueReference="1329" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 641 -->
    <ScalarVariable name="target13_m3_vertical_rate" valueReference="1330" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 642 -->
    <ScalarVariable name="target13_m3_accel" valueReference="1331" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 643 -->
    <ScalarVariable name="target13_m4_at" valueReference="1332" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 644 -->
    <ScalarVariable name="target13_m4_turn_rate" valueReference="1333" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 645 -->
    <ScalarVariable name="target13_m4_vertical_rate" valueReference="1334" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 646 -->
    <ScalarVariable name="target13_m4_accel" valueReference="1335" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 647 -->
    <ScalarVariable name="target13_m5_at" valueReference="1336" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 648 -->
    <ScalarVariable name="target13_m5_turn_rate" valueReference="1337" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 649 -->
    <ScalarVariable name="target13_m5_vertical_rate" valueReference="1338" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 650 -->
    <ScalarVariable name="target13_m5_accel" valueReference="1339" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 651 -->
    <ScalarVariable name="target13_m6_at" valueReference="1340" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 652 -->
    <ScalarVariable name="target13_m6_turn_rate" valueReference="1341" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 653 -->
    <ScalarVariable name="target13_m6_vertical_rate" valueReference="1342" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 654 -->
    <ScalarVariable name="target13_m6_accel" valueReference="1343" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 655 -->
    <ScalarVariable name="target13_m7_at" valueReference="1344" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 656 -->
    <ScalarVariable name="target13_m7_turn_rate" valueReference="1345" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 657 -->
    <ScalarVariable name="target13_m7_vertical_rate" valueReference="1346" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 658 -->
    <ScalarVariable name="target13_m7_accel" valueReference="1347" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 659 -->
    <ScalarVariable name="target13_m8_at" valueReference="1348" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 660 -->
    <ScalarVariable name="target13_m8_turn_rate" valueReference="1349" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 661 -->
    <ScalarVariable name="target13_m8_vertical_rate" valueReference="1350" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 662 -->
    <ScalarVariable name="target13_m8_accel" valueReference="1351" causality="parameter" variability="fixed" initial="exact" description="Target 13, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 663 -->
    <ScalarVariable name="target14_active" valueReference="1400" causality="parameter" variability="fixed" initial="exact" description="Target 14: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 664 -->
    <ScalarVariable name="target14_x0" valueReference="1401" causality="parameter" variability="fixed" initial="exact" description="Target 14: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 665 -->
    <ScalarVariable name="target14_y0" valueReference="1402" causality="parameter" variability="fixed" initial="exact" description="Target 14: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 666 -->
    <ScalarVariable name="target14_z0" valueReference="1403" causality="parameter" variability="fixed" initial="exact" description="Target 14: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 667 -->
    <ScalarVariable name="target14_vx0" valueReference="1404" causality="parameter" variability="fixed" initial="exact" description="Target 14: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 668 -->
    <ScalarVariable name="target14_vy0" valueReference="1405" causality="parameter" variability="fixed" initial="exact" description="Target 14: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 669 -->
    <ScalarVariable name="target14_vz0" valueReference="1406" causality="parameter" variability="fixed" initial="exact" description="Target 14: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 670 -->
    <ScalarVariable name="target14_a" valueReference="1407" causality="parameter" variability="fixed" initial="exact" description="Target 14: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 671 -->
    <ScalarVariable name="target14_b" valueReference="1408" causality="parameter" variability="fixed" initial="exact" description="Target 14: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 672 -->
    <ScalarVariable name="target14_c" valueReference="1409" causality="parameter" variability="fixed" initial="exact" description="Target 14: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 673 -->
    <ScalarVariable name="target14_x" valueReference="1410" causality="output" variability="continuous" description="Target 14: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 674 -->
    <ScalarVariable name="target14_y" valueReference="1411" causality="output" variability="continuous" description="Target 14: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 675 -->
    <ScalarVariable name="target14_z" valueReference="1412" causality="output" variability="continuous" description="Target 14: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 676 -->
    <ScalarVariable name="target14_vx" valueReference="1413" causality="output" variability="continuous" description="Target 14: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 677 -->
    <ScalarVariable name="target14_vy" valueReference="1414" causality="output" variability="continuous" description="Target 14: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 678 -->
    <ScalarVariable name="target14_vz" valueReference="1415" causality="output" variability="continuous" description="Target 14: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 679 -->
    <ScalarVariable name="target14_manoeuvres" valueReference="1416" causality="parameter" variability="fixed" initial="exact" description="Target 14: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 680 -->
    <ScalarVariable name="target14_m1_at" valueReference="1420" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 681 -->
    <ScalarVariable name="target14_m1_turn_rate" valueReference="1421" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 682 -->
    <ScalarVariable name="target14_m1_vertical_rate" valueReference="1422" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 683 -->
    <ScalarVariable name="target14_m1_accel" valueReference="1423" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 684 -->
    <ScalarVariable name="target14_m2_at" valueReference="1424" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 685 -->
    <ScalarVariable name="target14_m2_turn_rate" valueReference="1425" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 686 -->
    <ScalarVariable name="target14_m2_vertical_rate" valueReference="1426" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 687 -->
    <ScalarVariable name="target14_m2_accel" valueReference="1427" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 688 -->
    <ScalarVariable name="target14_m3_at" valueReference="1428" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 689 -->
    <ScalarVariable name="target14_m3_turn_rate" valueReference="1429" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 690 -->
    <ScalarVariable name="target14_m3_vertical_rate" valueReference="1430" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 691 -->
    <ScalarVariable name="target14_m3_accel" valueReference="1431" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 692 -->
    <ScalarVariable name="target14_m4_at" valueReference="1432" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 693 -->
    <ScalarVariable name="target14_m4_turn_rate" valueReference="1433" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 694 -->
    <ScalarVariable name="target14_m4_vertical_rate" valueReference="1434" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 695 -->
    <ScalarVariable name="target14_m4_accel" valueReference="1435" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 696 -->
    <ScalarVariable name="target14_m5_at" valueReference="1436" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 697 -->
    <ScalarVariable name="target14_m5_turn_rate" valueReference="1437" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 698 -->
    <ScalarVariable name="target14_m5_vertical_rate" valueReference="1438" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 699 -->
    <ScalarVariable name="target14_m5_accel" valueReference="1439" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 700 -->
    <ScalarVariable name="target14_m6_at" valueReference="1440" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 701 -->
    <ScalarVariable name="target14_m6_turn_rate" valueReference="1441" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 702 -->
    <ScalarVariable name="target14_m6_vertical_rate" valueReference="1442" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 703 -->
    <ScalarVariable name="target14_m6_accel" valueReference="1443" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 704 -->
    <ScalarVariable name="target14_m7_at" valueReference="1444" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 705 -->
    <ScalarVariable name="target14_m7_turn_rate" valueReference="1445" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 706 -->
    <ScalarVariable name="target14_m7_vertical_rate" valueReference="1446" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 707 -->
    <ScalarVariable name="target14_m7_accel" valueReference="1447" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 708 -->
    <ScalarVariable name="target14_m8_at" valueReference="1448" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 709 -->
    <ScalarVariable name="target14_m8_turn_rate" valueReference="1449" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 710 -->
    <ScalarVariable name="target14_m8_vertical_rate" valueReference="1450" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 711 -->
    <ScalarVariable name="target14_m8_accel" valueReference="1451" causality="parameter" variability="fixed" initial="exact" description="Target 14, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 712 -->
    <ScalarVariable name="target15_active" valueReference="1500" causality="parameter" variability="fixed" initial="exact" description="Target 15: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 713 -->
    <ScalarVariable name="target15_x0" valueReference="1501" causality="parameter" variability="fixed" initial="exact" description="Target 15: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 714 -->
    <ScalarVariable name="target15_y0" valueReference="1502" causality="parameter" variability="fixed" initial="exact" description="Target 15: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 715 -->
    <ScalarVariable name="target15_z0" valueReference="1503" causality="parameter" variability="fixed" initial="exact" description="Target 15: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 716 -->
    <ScalarVariable name="target15_vx0" valueReference="1504" causality="parameter" variability="fixed" initial="exact" description="Target 15: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 717 -->
    <ScalarVariable name="target15_vy0" valueReference="1505" causality="parameter" variability="fixed" initial="exact" description="Target 15: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 718 -->
    <ScalarVariable name="target15_vz0" valueReference="1506" causality="parameter" variability="fixed" initial="exact" description="Target 15: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 719 -->
    <ScalarVariable name="target15_a" valueReference="1507" causality="parameter" variability="fixed" initial="exact" description="Target 15: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 720 -->
    <ScalarVariable name="target15_b" valueReference="1508" causality="parameter" variability="fixed" initial="exact" description="Target 15: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 721 -->
    <ScalarVariable name="target15_c" valueReference="1509" causality="parameter" variability="fixed" initial="exact" description="Target 15: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 722 -->
    <ScalarVariable name="target15_x" valueReference="1510" causality="output" variability="continuous" description="Target 15: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 723 -->
    <ScalarVariable name="target15_y" valueReference="1511" causality="output" variability="continuous" description="Target 15: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 724 -->
    <ScalarVariable name="target15_z" valueReference="1512" causality="output" variability="continuous" description="Target 15: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 725 -->
    <ScalarVariable name="target15_vx" valueReference="1513" causality="output" variability="continuous" description="Target 15: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 726 -->
    <ScalarVariable name="target15_vy" valueReference="1514" causality="output" variability="continuous" description="Target 15: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 727 -->
    <ScalarVariable name="target15_vz" valueReference="1515" causality="output" variability="continuous" description="Target 15: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 728 -->
    <ScalarVariable name="target15_manoeuvres" valueReference="1516" causality="parameter" variability="fixed" initial="exact" description="Target 15: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 729 -->
    <ScalarVariable name="target15_m1_at" valueReference="1520" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 730 -->
    <ScalarVariable name="target15_m1_turn_rate" valueReference="1521" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 731 -->
    <ScalarVariable name="target15_m1_vertical_rate" valueReference="1522" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 732 -->
    <ScalarVariable name="target15_m1_accel" valueReference="1523" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 733 -->
    <ScalarVariable name="target15_m2_at" valueReference="1524" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 734 -->
    <ScalarVariable name="target15_m2_turn_rate" valueReference="1525" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 735 -->
    <ScalarVariable name="target15_m2_vertical_rate" valueReference="1526" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 736 -->
    <ScalarVariable name="target15_m2_accel" valueReference="1527" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 737 -->
    <ScalarVariable name="target15_m3_at" valueReference="1528" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 738 -->
    <ScalarVariable name="target15_m3_turn_rate" valueReference="1529" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 739 -->
    <ScalarVariable name="target15_m3_vertical_rate" valueReference="1530" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 740 -->
    <ScalarVariable name="target15_m3_accel" valueReference="1531" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 741 -->
    <ScalarVariable name="target15_m4_at" valueReference="1532" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 742 -->
    <ScalarVariable name="target15_m4_turn_rate" valueReference="1533" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 743 -->
    <ScalarVariable name="target15_m4_vertical_rate" valueReference="1534" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 744 -->
    <ScalarVariable name="target15_m4_accel" valueReference="1535" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 745 -->
    <ScalarVariable name="target15_m5_at" valueReference="1536" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 746 -->
    <ScalarVariable name="target15_m5_turn_rate" valueReference="1537" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 747 -->
    <ScalarVariable name="target15_m5_vertical_rate" valueReference="1538" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 748 -->
    <ScalarVariable name="target15_m5_accel" valueReference="1539" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 749 -->
    <ScalarVariable name="target15_m6_at" valueReference="1540" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 750 -->
    <ScalarVariable name="target15_m6_turn_rate" valueReference="1541" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 751 -->
    <ScalarVariable name="target15_m6_vertical_rate" valueReference="1542" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 752 -->
    <ScalarVariable name="target15_m6_accel" valueReference="1543" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 753 -->
    <ScalarVariable name="target15_m7_at" valueReference="1544" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 754 -->
    <ScalarVariable name="target15_m7_turn_rate" valueReference="1545" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 755 -->
    <ScalarVariable name="target15_m7_vertical_rate" valueReference="1546" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 756 -->
    <ScalarVariable name="target15_m7_accel" valueReference="1547" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 757 -->
    <ScalarVariable name="target15_m8_at" valueReference="1548" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 758 -->
    <ScalarVariable name="target15_m8_turn_rate" valueReference="1549" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 759 -->
    <ScalarVariable name="target15_m8_vertical_rate" valueReference="1550" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 760 -->
    <ScalarVariable name="target15_m8_accel" valueReference="1551" causality="parameter" variability="fixed" initial="exact" description="Target 15, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 761 -->
    <ScalarVariable name="target16_active" valueReference="1600" causality="parameter" variability="fixed" initial="exact" description="Target 16: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 762 -->
    <ScalarVariable name="target16_x0" valueReference="1601" causality="parameter" variability="fixed" initial="exact" description="Target 16: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 763 -->
    <ScalarVariable name="target16_y0" valueReference="1602" causality="parameter" variability="fixed" initial="exact" description="Target 16: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 764 -->
    <ScalarVariable name="target16_z0" valueReference="1603" causality="parameter" variability="fixed" initial="exact" description="Target 16: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 765 -->
    <ScalarVariable name="target16_vx0" valueReference="1604" causality="parameter" variability="fixed" initial="exact" description="Target 16: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 766 -->
    <ScalarVariable name="target16_vy0" valueReference="1605" causality="parameter" variability="fixed" initial="exact" description="Target 16: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 767 -->
    <ScalarVariable name="target16_vz0" valueReference="1606" causality="parameter" variability="fixed" initial="exact" description="Target 16: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 768 -->
    <ScalarVariable name="target16_a" valueReference="1607" causality="parameter" variability="fixed" initial="exact" description="Target 16: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 769 -->
    <ScalarVariable name="target16_b" valueReference="1608" causality="parameter" variability="fixed" initial="exact" description="Target 16: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 770 -->
    <ScalarVariable name="target16_c" valueReference="1609" causality="parameter" variability="fixed" initial="exact" description="Target 16: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 771 -->
    <ScalarVariable name="target16_x" valueReference="1610" causality="output" variability="continuous" description="Target 16: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 772 -->
    <ScalarVariable name="target16_y" valueReference="1611" causality="output" variability="continuous" description="Target 16: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 773 -->
    <ScalarVariable name="target16_z" valueReference="1612" causality="output" variability="continuous" description="Target 16: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 774 -->
    <ScalarVariable name="target16_vx" valueReference="1613" causality="output" variability="continuous" description="Target 16: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 775 -->
    <ScalarVariable name="target16_vy" valueReference="1614" causality="output" variability="continuous" description="Target 16: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 776 -->
    <ScalarVariable name="target16_vz" valueReference="1615" causality="output" variability="continuous" description="Target 16: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 777 -->
    <ScalarVariable name="target16_manoeuvres" valueReference="1616" causality="parameter" variability="fixed" initial="exact" description="Target 16: manoeuvres in use (0..8); 0 flies at constant velocity">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 778 -->
    <ScalarVariable name="target16_m1_at" valueReference="1620" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 1: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 779 -->
    <ScalarVariable name="target16_m1_turn_rate" valueReference="1621" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 1: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 780 -->
    <ScalarVariable name="target16_m1_vertical_rate" valueReference="1622" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 1: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 781 -->
    <ScalarVariable name="target16_m1_accel" valueReference="1623" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 1: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 782 -->
    <ScalarVariable name="target16_m2_at" valueReference="1624" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 2: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 783 -->
    <ScalarVariable name="target16_m2_turn_rate" valueReference="1625" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 2: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 784 -->
    <ScalarVariable name="target16_m2_vertical_rate" valueReference="1626" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 2: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 785 -->
    <ScalarVariable name="target16_m2_accel" valueReference="1627" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 2: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 786 -->
    <ScalarVariable name="target16_m3_at" valueReference="1628" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 3: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 787 -->
    <ScalarVariable name="target16_m3_turn_rate" valueReference="1629" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 3: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 788 -->
    <ScalarVariable name="target16_m3_vertical_rate" valueReference="1630" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 3: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 789 -->
    <ScalarVariable name="target16_m3_accel" valueReference="1631" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 3: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 790 -->
    <ScalarVariable name="target16_m4_at" valueReference="1632" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 4: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 791 -->
    <ScalarVariable name="target16_m4_turn_rate" valueReference="1633" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 4: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 792 -->
    <ScalarVariable name="target16_m4_vertical_rate" valueReference="1634" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 4: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 793 -->
    <ScalarVariable name="target16_m4_accel" valueReference="1635" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 4: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 794 -->
    <ScalarVariable name="target16_m5_at" valueReference="1636" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 5: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 795 -->
    <ScalarVariable name="target16_m5_turn_rate" valueReference="1637" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 5: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 796 -->
    <ScalarVariable name="target16_m5_vertical_rate" valueReference="1638" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 5: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 797 -->
    <ScalarVariable name="target16_m5_accel" valueReference="1639" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 5: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 798 -->
    <ScalarVariable name="target16_m6_at" valueReference="1640" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 6: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 799 -->
    <ScalarVariable name="target16_m6_turn_rate" valueReference="1641" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 6: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 800 -->
    <ScalarVariable name="target16_m6_vertical_rate" valueReference="1642" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 6: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 801 -->
    <ScalarVariable name="target16_m6_accel" valueReference="1643" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 6: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 802 -->
    <ScalarVariable name="target16_m7_at" valueReference="1644" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 7: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 803 -->
    <ScalarVariable name="target16_m7_turn_rate" valueReference="1645" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 7: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 804 -->
    <ScalarVariable name="target16_m7_vertical_rate" valueReference="1646" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 7: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 805 -->
    <ScalarVariable name="target16_m7_accel" valueReference="1647" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 7: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 806 -->
    <ScalarVariable name="target16_m8_at" valueReference="1648" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 8: start time (FMU time); its rates hold until the next manoeuvre's">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 807 -->
    <ScalarVariable name="target16_m8_turn_rate" valueReference="1649" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 8: turn rate of the course, counter-clockwise seen from above">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 808 -->
    <ScalarVariable name="target16_m8_vertical_rate" valueReference="1650" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 8: vertical speed (up)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 809 -->
    <ScalarVariable name="target16_m8_accel" valueReference="1651" causality="parameter" variability="fixed" initial="exact" description="Target 16, manoeuvre 8: horizontal acceleration along the course">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies=""/>
      <Unknown index="529" dependencies=""/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies=""/>
      <Unknown index="579" dependencies=""/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="624" dependencies=""/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="627" dependencies=""/>
      <Unknown index="628" dependencies=""/>
      <Unknown index="629" dependencies=""/>
      <Unknown index="673" dependencies=""/>
      <Unknown index="674" dependencies=""/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies=""/>
      <Unknown index="724" dependencies=""/>
      <Unknown index="725" dependencies=""/>
      <Unknown index="726" dependencies=""/>
      <Unknown index="727" dependencies=""/>
      <Unknown index="771" dependencies=""/>
      <Unknown index="772" dependencies=""/>
      <Unknown index="773" dependencies=""/>
      <Unknown index="774" dependencies=""/>
      <Unknown index="775" dependencies=""/>
      <Unknown index="776" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
