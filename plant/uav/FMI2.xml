<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="UAVPlant" guid="@INSTANTIATION_TOKEN@"
  description="Own UAV (constant-speed point mass, coordinated turn, first-order bank and pitch lags) and 16 constant-velocity targets with ellipsoidal protection regions"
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
    <ScalarVariable name="target2_active" valueReference="200" causality="parameter" variability="fixed" initial="exact" description="Target 2: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="target2_x0" valueReference="201" causality="parameter" variability="fixed" initial="exact" description="Target 2: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="target2_y0" valueReference="202" causality="parameter" variability="fixed" initial="exact" description="Target 2: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="target2_z0" valueReference="203" causality="parameter" variability="fixed" initial="exact" description="Target 2: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="target2_vx0" valueReference="204" causality="parameter" variability="fixed" initial="exact" description="Target 2: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="target2_vy0" valueReference="205" causality="parameter" variability="fixed" initial="exact" description="Target 2: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="target2_vz0" valueReference="206" causality="parameter" variability="fixed" initial="exact" description="Target 2: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="target2_a" valueReference="207" causality="parameter" variability="fixed" initial="exact" description="Target 2: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="target2_b" valueReference="208" causality="parameter" variability="fixed" initial="exact" description="Target 2: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="target2_c" valueReference="209" causality="parameter" variability="fixed" initial="exact" description="Target 2: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="target2_x" valueReference="210" causality="output" variability="continuous" description="Target 2: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="target2_y" valueReference="211" causality="output" variability="continuous" description="Target 2: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="target2_z" valueReference="212" causality="output" variability="continuous" description="Target 2: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="target2_vx" valueReference="213" causality="output" variability="continuous" description="Target 2: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="target2_vy" valueReference="214" causality="output" variability="continuous" description="Target 2: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="target2_vz" valueReference="215" causality="output" variability="continuous" description="Target 2: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="target3_active" valueReference="300" causality="parameter" variability="fixed" initial="exact" description="Target 3: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="target3_x0" valueReference="301" causality="parameter" variability="fixed" initial="exact" description="Target 3: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="target3_y0" valueReference="302" causality="parameter" variability="fixed" initial="exact" description="Target 3: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="target3_z0" valueReference="303" causality="parameter" variability="fixed" initial="exact" description="Target 3: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="target3_vx0" valueReference="304" causality="parameter" variability="fixed" initial="exact" description="Target 3: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="target3_vy0" valueReference="305" causality="parameter" variability="fixed" initial="exact" description="Target 3: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="target3_vz0" valueReference="306" causality="parameter" variability="fixed" initial="exact" description="Target 3: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="target3_a" valueReference="307" causality="parameter" variability="fixed" initial="exact" description="Target 3: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="target3_b" valueReference="308" causality="parameter" variability="fixed" initial="exact" description="Target 3: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="target3_c" valueReference="309" causality="parameter" variability="fixed" initial="exact" description="Target 3: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="target3_x" valueReference="310" causality="output" variability="continuous" description="Target 3: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="target3_y" valueReference="311" causality="output" variability="continuous" description="Target 3: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="target3_z" valueReference="312" causality="output" variability="continuous" description="Target 3: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="target3_vx" valueReference="313" causality="output" variability="continuous" description="Target 3: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="target3_vy" valueReference="314" causality="output" variability="continuous" description="Target 3: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="target3_vz" valueReference="315" causality="output" variability="continuous" description="Target 3: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="target4_active" valueReference="400" causality="parameter" variability="fixed" initial="exact" description="Target 4: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="target4_x0" valueReference="401" causality="parameter" variability="fixed" initial="exact" description="Target 4: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="target4_y0" valueReference="402" causality="parameter" variability="fixed" initial="exact" description="Target 4: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="target4_z0" valueReference="403" causality="parameter" variability="fixed" initial="exact" description="Target 4: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="target4_vx0" valueReference="404" causality="parameter" variability="fixed" initial="exact" description="Target 4: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="target4_vy0" valueReference="405" causality="parameter" variability="fixed" initial="exact" description="Target 4: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="target4_vz0" valueReference="406" causality="parameter" variability="fixed" initial="exact" description="Target 4: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="target4_a" valueReference="407" causality="parameter" variability="fixed" initial="exact" description="Target 4: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="target4_b" valueReference="408" causality="parameter" variability="fixed" initial="exact" description="Target 4: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="target4_c" valueReference="409" causality="parameter" variability="fixed" initial="exact" description="Target 4: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="target4_x" valueReference="410" causality="output" variability="continuous" description="Target 4: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="target4_y" valueReference="411" causality="output" variability="continuous" description="Target 4: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="target4_z" valueReference="412" causality="output" variability="continuous" description="Target 4: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="target4_vx" valueReference="413" causality="output" variability="continuous" description="Target 4: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="target4_vy" valueReference="414" causality="output" variability="continuous" description="Target 4: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="target4_vz" valueReference="415" causality="output" variability="continuous" description="Target 4: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="target5_active" valueReference="500" causality="parameter" variability="fixed" initial="exact" description="Target 5: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="target5_x0" valueReference="501" causality="parameter" variability="fixed" initial="exact" description="Target 5: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="target5_y0" valueReference="502" causality="parameter" variability="fixed" initial="exact" description="Target 5: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="target5_z0" valueReference="503" causality="parameter" variability="fixed" initial="exact" description="Target 5: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="target5_vx0" valueReference="504" causality="parameter" variability="fixed" initial="exact" description="Target 5: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="target5_vy0" valueReference="505" causality="parameter" variability="fixed" initial="exact" description="Target 5: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="target5_vz0" valueReference="506" causality="parameter" variability="fixed" initial="exact" description="Target 5: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="target5_a" valueReference="507" causality="parameter" variability="fixed" initial="exact" description="Target 5: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="target5_b" valueReference="508" causality="parameter" variability="fixed" initial="exact" description="Target 5: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="target5_c" valueReference="509" causality="parameter" variability="fixed" initial="exact" description="Target 5: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="target5_x" valueReference="510" causality="output" variability="continuous" description="Target 5: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="target5_y" valueReference="511" causality="output" variability="continuous" description="Target 5: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="target5_z" valueReference="512" causality="output" variability="continuous" description="Target 5: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="target5_vx" valueReference="513" causality="output" variability="continuous" description="Target 5: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="target5_vy" valueReference="514" causality="output" variability="continuous" description="Target 5: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="target5_vz" valueReference="515" causality="output" variability="continuous" description="Target 5: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="target6_active" valueReference="600" causality="parameter" variability="fixed" initial="exact" description="Target 6: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="target6_x0" valueReference="601" causality="parameter" variability="fixed" initial="exact" description="Target 6: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="target6_y0" valueReference="602" causality="parameter" variability="fixed" initial="exact" description="Target 6: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="target6_z0" valueReference="603" causality="parameter" variability="fixed" initial="exact" description="Target 6: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="target6_vx0" valueReference="604" causality="parameter" variability="fixed" initial="exact" description="Target 6: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="target6_vy0" valueReference="605" causality="parameter" variability="fixed" initial="exact" description="Target 6: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="target6_vz0" valueReference="606" causality="parameter" variability="fixed" initial="exact" description="Target 6: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="target6_a" valueReference="607" causality="parameter" variability="fixed" initial="exact" description="Target 6: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="target6_b" valueReference="608" causality="parameter" variability="fixed" initial="exact" description="Target 6: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="target6_c" valueReference="609" causality="parameter" variability="fixed" initial="exact" description="Target 6: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="target6_x" valueReference="610" causality="output" variability="continuous" description="Target 6: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="target6_y" valueReference="611" causality="output" variability="continuous" description="Target 6: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="target6_z" valueReference="612" causality="output" variability="continuous" description="Target 6: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="target6_vx" valueReference="613" causality="output" variability="continuous" description="Target 6: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="target6_vy" valueReference="614" causality="output" variability="continuous" description="Target 6: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="target6_vz" valueReference="615" causality="output" variability="continuous" description="Target 6: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="target7_active" valueReference="700" causality="parameter" variability="fixed" initial="exact" description="Target 7: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="target7_x0" valueReference="701" causality="parameter" variability="fixed" initial="exact" description="Target 7: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="target7_y0" valueReference="702" causality="parameter" variability="fixed" initial="exact" description="Target 7: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="target7_z0" valueReference="703" causality="parameter" variability="fixed" initial="exact" description="Target 7: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="target7_vx0" valueReference="704" causality="parameter" variability="fixed" initial="exact" description="Target 7: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="target7_vy0" valueReference="705" causality="parameter" variability="fixed" initial="exact" description="Target 7: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="target7_vz0" valueReference="706" causality="parameter" variability="fixed" initial="exact" description="Target 7: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="target7_a" valueReference="707" causality="parameter" variability="fixed" initial="exact" description="Target 7: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="target7_b" valueReference="708" causality="parameter" variability="fixed" initial="exact" description="Target 7: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="target7_c" valueReference="709" causality="parameter" variability="fixed" initial="exact" description="Target 7: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="target7_x" valueReference="710" causality="output" variability="continuous" description="Target 7: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="target7_y" valueReference="711" causality="output" variability="continuous" description="Target 7: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="target7_z" valueReference="712" causality="output" variability="continuous" description="Target 7: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="target7_vx" valueReference="713" causality="output" variability="continuous" description="Target 7: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="target7_vy" valueReference="714" causality="output" variability="continuous" description="Target 7: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="target7_vz" valueReference="715" causality="output" variability="continuous" description="Target 7: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="target8_active" valueReference="800" causality="parameter" variability="fixed" initial="exact" description="Target 8: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="target8_x0" valueReference="801" causality="parameter" variability="fixed" initial="exact" description="Target 8: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="target8_y0" valueReference="802" causality="parameter" variability="fixed" initial="exact" description="Target 8: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="target8_z0" valueReference="803" causality="parameter" variability="fixed" initial="exact" description="Target 8: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="target8_vx0" valueReference="804" causality="parameter" variability="fixed" initial="exact" description="Target 8: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="target8_vy0" valueReference="805" causality="parameter" variability="fixed" initial="exact" description="Target 8: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="target8_vz0" valueReference="806" causality="parameter" variability="fixed" initial="exact" description="Target 8: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="target8_a" valueReference="807" causality="parameter" variability="fixed" initial="exact" description="Target 8: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="target8_b" valueReference="808" causality="parameter" variability="fixed" initial="exact" description="Target 8: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="target8_c" valueReference="809" causality="parameter" variability="fixed" initial="exact" description="Target 8: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="target8_x" valueReference="810" causality="output" variability="continuous" description="Target 8: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="target8_y" valueReference="811" causality="output" variability="continuous" description="Target 8: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="target8_z" valueReference="812" causality="output" variability="continuous" description="Target 8: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="target8_vx" valueReference="813" causality="output" variability="continuous" description="Target 8: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="target8_vy" valueReference="814" causality="output" variability="continuous" description="Target 8: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="target8_vz" valueReference="815" causality="output" variability="continuous" description="Target 8: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="target9_active" valueReference="900" causality="parameter" variability="fixed" initial="exact" description="Target 9: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="target9_x0" valueReference="901" causality="parameter" variability="fixed" initial="exact" description="Target 9: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="target9_y0" valueReference="902" causality="parameter" variability="fixed" initial="exact" description="Target 9: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="target9_z0" valueReference="903" causality="parameter" variability="fixed" initial="exact" description="Target 9: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="target9_vx0" valueReference="904" causality="parameter" variability="fixed" initial="exact" description="Target 9: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="target9_vy0" valueReference="905" causality="parameter" variability="fixed" initial="exact" description="Target 9: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="target9_vz0" valueReference="906" causality="parameter" variability="fixed" initial="exact" description="Target 9: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="target9_a" valueReference="907" causality="parameter" variability="fixed" initial="exact" description="Target 9: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="target9_b" valueReference="908" causality="parameter" variability="fixed" initial="exact" description="Target 9: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="target9_c" valueReference="909" causality="parameter" variability="fixed" initial="exact" description="Target 9: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="target9_x" valueReference="910" causality="output" variability="continuous" description="Target 9: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="target9_y" valueReference="911" causality="output" variability="continuous" description="Target 9: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="target9_z" valueReference="912" causality="output" variability="continuous" description="Target 9: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="target9_vx" valueReference="913" causality="output" variability="continuous" description="Target 9: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="target9_vy" valueReference="914" causality="output" variability="continuous" description="Target 9: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="target9_vz" valueReference="915" causality="output" variability="continuous" description="Target 9: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="target10_active" valueReference="1000" causality="parameter" variability="fixed" initial="exact" description="Target 10: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="target10_x0" valueReference="1001" causality="parameter" variability="fixed" initial="exact" description="Target 10: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="target10_y0" valueReference="1002" causality="parameter" variability="fixed" initial="exact" description="Target 10: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="target10_z0" valueReference="1003" causality="parameter" variability="fixed" initial="exact" description="Target 10: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="target10_vx0" valueReference="1004" causality="parameter" variability="fixed" initial="exact" description="Target 10: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="target10_vy0" valueReference="1005" causality="parameter" variability="fixed" initial="exact" description="Target 10: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="target10_vz0" valueReference="1006" causality="parameter" variability="fixed" initial="exact" description="Target 10: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="target10_a" valueReference="1007" causality="parameter" variability="fixed" initial="exact" description="Target 10: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="target10_b" valueReference="1008" causality="parameter" variability="fixed" initial="exact" description="Target 10: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="target10_c" valueReference="1009" causality="parameter" variability="fixed" initial="exact" description="Target 10: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="target10_x" valueReference="1010" causality="output" variability="continuous" description="Target 10: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="target10_y" valueReference="1011" causality="output" variability="continuous" description="Target 10: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="target10_z" valueReference="1012" causality="output" variability="continuous" description="Target 10: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="target10_vx" valueReference="1013" causality="output" variability="continuous" description="Target 10: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="target10_vy" valueReference="1014" causality="output" variability="continuous" description="Target 10: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="target10_vz" valueReference="1015" causality="output" variability="continuous" description="Target 10: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="target11_active" valueReference="1100" causality="parameter" variability="fixed" initial="exact" description="Target 11: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="target11_x0" valueReference="1101" causality="parameter" variability="fixed" initial="exact" description="Target 11: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="target11_y0" valueReference="1102" causality="parameter" variability="fixed" initial="exact" description="Target 11: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="target11_z0" valueReference="1103" causality="parameter" variability="fixed" initial="exact" description="Target 11: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="target11_vx0" valueReference="1104" causality="parameter" variability="fixed" initial="exact" description="Target 11: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="target11_vy0" valueReference="1105" causality="parameter" variability="fixed" initial="exact" description="Target 11: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="target11_vz0" valueReference="1106" causality="parameter" variability="fixed" initial="exact" description="Target 11: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="target11_a" valueReference="1107" causality="parameter" variability="fixed" initial="exact" description="Target 11: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="target11_b" valueReference="1108" causality="parameter" variability="fixed" initial="exact" description="Target 11: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="target11_c" valueReference="1109" causality="parameter" variability="fixed" initial="exact" description="Target 11: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="target11_x" valueReference="1110" causality="output" variability="continuous" description="Target 11: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="target11_y" valueReference="1111" causality="output" variability="continuous" description="Target 11: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="target11_z" valueReference="1112" causality="output" variability="continuous" description="Target 11: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="target11_vx" valueReference="1113" causality="output" variability="continuous" description="Target 11: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="target11_vy" valueReference="1114" causality="output" variability="continuous" description="Target 11: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="target11_vz" valueReference="1115" causality="output" variability="continuous" description="Target 11: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="target12_active" valueReference="1200" causality="parameter" variability="fixed" initial="exact" description="Target 12: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="target12_x0" valueReference="1201" causality="parameter" variability="fixed" initial="exact" description="Target 12: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="target12_y0" valueReference="1202" causality="parameter" variability="fixed" initial="exact" description="Target 12: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="target12_z0" valueReference="1203" causality="parameter" variability="fixed" initial="exact" description="Target 12: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="target12_vx0" valueReference="1204" causality="parameter" variability="fixed" initial="exact" description="Target 12: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="target12_vy0" valueReference="1205" causality="parameter" variability="fixed" initial="exact" description="Target 12: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="target12_vz0" valueReference="1206" causality="parameter" variability="fixed" initial="exact" description="Target 12: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="target12_a" valueReference="1207" causality="parameter" variability="fixed" initial="exact" description="Target 12: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="target12_b" valueReference="1208" causality="parameter" variability="fixed" initial="exact" description="Target 12: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="target12_c" valueReference="1209" causality="parameter" variability="fixed" initial="exact" description="Target 12: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="target12_x" valueReference="1210" causality="output" variability="continuous" description="Target 12: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="target12_y" valueReference="1211" causality="output" variability="continuous" description="Target 12: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="target12_z" valueReference="1212" causality="output" variability="continuous" description="Target 12: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="target12_vx" valueReference="1213" causality="output" variability="continuous" description="Target 12: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="target12_vy" valueReference="1214" causality="output" variability="continuous" description="Target 12: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="target12_vz" valueReference="1215" causality="output" variability="continuous" description="Target 12: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="target13_active" valueReference="1300" causality="parameter" variability="fixed" initial="exact" description="Target 13: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="target13_x0" valueReference="1301" causality="parameter" variability="fixed" initial="exact" description="Target 13: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="target13_y0" valueReference="1302" causality="parameter" variability="fixed" initial="exact" description="Target 13: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="target13_z0" valueReference="1303" causality="parameter" variability="fixed" initial="exact" description="Target 13: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="target13_vx0" valueReference="1304" causality="parameter" variability="fixed" initial="exact" description="Target 13: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="target13_vy0" valueReference="1305" causality="parameter" variability="fixed" initial="exact" description="Target 13: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="target13_vz0" valueReference="1306" causality="parameter" variability="fixed" initial="exact" description="Target 13: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="target13_a" valueReference="1307" causality="parameter" variability="fixed" initial="exact" description="Target 13: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="target13_b" valueReference="1308" causality="parameter" variability="fixed" initial="exact" description="Target 13: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="target13_c" valueReference="1309" causality="parameter" variability="fixed" initial="exact" description="Target 13: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="target13_x" valueReference="1310" causality="output" variability="continuous" description="Target 13: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="target13_y" valueReference="1311" causality="output" variability="continuous" description="Target 13: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="target13_z" valueReference="1312" causality="output" variability="continuous" description="Target 13: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="target13_vx" valueReference="1313" causality="output" variability="continuous" description="Target 13: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="target13_vy" valueReference="1314" causality="output" variability="continuous" description="Target 13: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="target13_vz" valueReference="1315" causality="output" variability="continuous" description="Target 13: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="target14_active" valueReference="1400" causality="parameter" variability="fixed" initial="exact" description="Target 14: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="target14_x0" valueReference="1401" causality="parameter" variability="fixed" initial="exact" description="Target 14: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="target14_y0" valueReference="1402" causality="parameter" variability="fixed" initial="exact" description="Target 14: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="target14_z0" valueReference="1403" causality="parameter" variability="fixed" initial="exact" description="Target 14: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="target14_vx0" valueReference="1404" causality="parameter" variability="fixed" initial="exact" description="Target 14: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="target14_vy0" valueReference="1405" causality="parameter" variability="fixed" initial="exact" description="Target 14: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="target14_vz0" valueReference="1406" causality="parameter" variability="fixed" initial="exact" description="Target 14: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="target14_a" valueReference="1407" causality="parameter" variability="fixed" initial="exact" description="Target 14: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="target14_b" valueReference="1408" causality="parameter" variability="fixed" initial="exact" description="Target 14: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="target14_c" valueReference="1409" causality="parameter" variability="fixed" initial="exact" description="Target 14: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="target14_x" valueReference="1410" causality="output" variability="continuous" description="Target 14: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="target14_y" valueReference="1411" causality="output" variability="continuous" description="Target 14: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="target14_z" valueReference="1412" causality="output" variability="continuous" description="Target 14: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="target14_vx" valueReference="1413" causality="output" variability="continuous" description="Target 14: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="target14_vy" valueReference="1414" causality="output" variability="continuous" description="Target 14: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="target14_vz" valueReference="1415" causality="output" variability="continuous" description="Target 14: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="target15_active" valueReference="1500" causality="parameter" variability="fixed" initial="exact" description="Target 15: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="target15_x0" valueReference="1501" causality="parameter" variability="fixed" initial="exact" description="Target 15: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="target15_y0" valueReference="1502" causality="parameter" variability="fixed" initial="exact" description="Target 15: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="target15_z0" valueReference="1503" causality="parameter" variability="fixed" initial="exact" description="Target 15: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="target15_vx0" valueReference="1504" causality="parameter" variability="fixed" initial="exact" description="Target 15: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="target15_vy0" valueReference="1505" causality="parameter" variability="fixed" initial="exact" description="Target 15: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="target15_vz0" valueReference="1506" causality="parameter" variability="fixed" initial="exact" description="Target 15: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="target15_a" valueReference="1507" causality="parameter" variability="fixed" initial="exact" description="Target 15: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="target15_b" valueReference="1508" causality="parameter" variability="fixed" initial="exact" description="Target 15: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="target15_c" valueReference="1509" causality="parameter" variability="fixed" initial="exact" description="Target 15: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="target15_x" valueReference="1510" causality="output" variability="continuous" description="Target 15: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="target15_y" valueReference="1511" causality="output" variability="continuous" description="Target 15: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="target15_z" valueReference="1512" causality="output" variability="continuous" description="Target 15: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="target15_vx" valueReference="1513" causality="output" variability="continuous" description="Target 15: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="target15_vy" valueReference="1514" causality="output" variability="continuous" description="Target 15: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="target15_vz" valueReference="1515" causality="output" variability="continuous" description="Target 15: Vertical velocity">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="target16_active" valueReference="1600" causality="parameter" variability="fixed" initial="exact" description="Target 16: Slot in use">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="target16_x0" valueReference="1601" causality="parameter" variability="fixed" initial="exact" description="Target 16: Position east at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="target16_y0" valueReference="1602" causality="parameter" variability="fixed" initial="exact" description="Target 16: Position north at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="target16_z0" valueReference="1603" causality="parameter" variability="fixed" initial="exact" description="Target 16: Altitude at the start time">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="target16_vx0" valueReference="1604" causality="parameter" variability="fixed" initial="exact" description="Target 16: Velocity east (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="target16_vy0" valueReference="1605" causality="parameter" variability="fixed" initial="exact" description="Target 16: Velocity north (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="target16_vz0" valueReference="1606" causality="parameter" variability="fixed" initial="exact" description="Target 16: Vertical velocity (constant)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="target16_a" valueReference="1607" causality="parameter" variability="fixed" initial="exact" description="Target 16: Ellipsoid semi-axis along x">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="target16_b" valueReference="1608" causality="parameter" variability="fixed" initial="exact" description="Target 16: Ellipsoid semi-axis along y">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="target16_c" valueReference="1609" causality="parameter" variability="fixed" initial="exact" description="Target 16: Ellipsoid semi-axis along z">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="target16_x" valueReference="1610" causality="output" variability="continuous" description="Target 16: Position east, x0 + vx0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="target16_y" valueReference="1611" causality="output" variability="continuous" description="Target 16: Position north, y0 + vy0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="target16_z" valueReference="1612" causality="output" variability="continuous" description="Target 16: Altitude, z0 + vz0 (t - t_start)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="target16_vx" valueReference="1613" causality="output" variability="continuous" description="Target 16: Velocity east">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="target16_vy" valueReference="1614" causality="output" variability="continuous" description="Target 16: Velocity north">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="target16_vz" valueReference="1615" causality="output" variability="continuous" description="Target 16: Vertical velocity">
      <Real unit="m/s"/>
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
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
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
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
