<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="LocomotiveTrack" guid="{357a0590-24eb-d681-6967-f7cba144be25}" description="Bo-Bo locomotive on Zhai's ballasted track with rail irregularity; the four traction drives are external (drive[k] connectors)" version="0.1.0" license="MIT" generationTool="locogear 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="LocomotiveTrack" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="2" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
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
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Why a call returned fmi2Error (always logged)"/>
    <Category name="logStatusWarning" description="Warnings of the FMU and its model"/>
    <Category name="logCalls" description="Every fmi2 function call with its arguments"/>
    <Category name="logModel" description="Information messages of the model"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.0001"/>
  <ModelVariables>
    <ScalarVariable name="speed" valueReference="1" description="Initial speed (default 27.78 m/s = 100 km/h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.2777777777777778" max="111.11111111111111" start="27.77777777777778"/>
    </ScalarVariable>
    <ScalarVariable name="traction.target_speed" valueReference="2" description="Target speed of the speed controller (default 27.78 m/s = 100 km/h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="111.11111111111111" start="27.77777777777778"/>
    </ScalarVariable>
    <ScalarVariable name="traction.train_resistance" valueReference="3" description="Resistance of the trailing train at the coupler (default 69.12 kN: 40 % of 4 x 1.2 MW at 100 km/h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000.0" start="69120.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.length" valueReference="4" description="Full track only: its length, rounded up to 2^a 3^b sleeper spans; 0 (default) runs on the moving track window, any distance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.mode_ratio" valueReference="5" description="Rail modes kept per sleeper (default 1: up to the pinned-pinned frequency, 1.44 kHz)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.end_margin" valueReference="9" description="Line position of the rearmost wheelset at the start; on a full track also the track beyond the vehicle at each end, the run stopping when the leading wheelset reaches the far one (default 20 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="6" description="Internal step of Zhai's method (default 2e-5 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="0.001" start="2e-5"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.class" valueReference="7" description="American vertical irregularity class 1 (worst) to 6, 0 for a smooth rail (default 6)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="6" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.seed" valueReference="8" description="Seed of the irregularity's random phases, &gt;= 0 (default 2019)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="2019"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].gear_force_x" valueReference="100" description="Mesh force on the gear centre (axle), x" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].gear_force_z" valueReference="101" description="Mesh force on the gear centre (axle), z" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].gear_torque" valueReference="102" description="Mesh torque on the wheelset, rolling direction" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].pinion_force_x" valueReference="103" description="Mesh force on the pinion centre (motor housing), x" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].pinion_force_z" valueReference="104" description="Mesh force on the pinion centre (motor housing), z" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].motor_torque" valueReference="110" description="Motor air-gap torque command (its reaction acts on the housing)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].gear_angle" valueReference="111" description="Gear (wheelset) angle, positive rolling forward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].gear_speed" valueReference="112" description="Gear (wheelset) spin speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].gear_center_x" valueReference="113" description="Gear centre (axle) displacement x, absolute incl. travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].gear_center_z" valueReference="114" description="Gear centre (axle) displacement z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].gear_center_vx" valueReference="115" description="Gear centre velocity x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].gear_center_vz" valueReference="116" description="Gear centre velocity z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].pinion_center_x" valueReference="117" description="Pinion centre (motor housing) displacement x, absolute incl. travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].pinion_center_z" valueReference="118" description="Pinion centre displacement z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].pinion_center_vx" valueReference="119" description="Pinion centre velocity x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[1].pinion_center_vz" valueReference="120" description="Pinion centre velocity z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].acc_z" valueReference="130" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].acc_x" valueReference="131" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="motor[1].acc_z" valueReference="132" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="motor[1].acc_x" valueReference="133" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_rail[1].normal_force" valueReference="134" description="Wheel-rail force on the wheelset (both wheels)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_rail[1].creep_force" valueReference="135" description="Wheel-rail force on the wheelset (both wheels)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].gear_force_x" valueReference="200" description="Mesh force on the gear centre (axle), x" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].gear_force_z" valueReference="201" description="Mesh force on the gear centre (axle), z" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].gear_torque" valueReference="202" description="Mesh torque on the wheelset, rolling direction" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].pinion_force_x" valueReference="203" description="Mesh force on the pinion centre (motor housing), x" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].pinion_force_z" valueReference="204" description="Mesh force on the pinion centre (motor housing), z" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].motor_torque" valueReference="210" description="Motor air-gap torque command (its reaction acts on the housing)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].gear_angle" valueReference="211" description="Gear (wheelset) angle, positive rolling forward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].gear_speed" valueReference="212" description="Gear (wheelset) spin speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].gear_center_x" valueReference="213" description="Gear centre (axle) displacement x, absolute incl. travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].gear_center_z" valueReference="214" description="Gear centre (axle) displacement z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].gear_center_vx" valueReference="215" description="Gear centre velocity x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].gear_center_vz" valueReference="216" description="Gear centre velocity z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].pinion_center_x" valueReference="217" description="Pinion centre (motor housing) displacement x, absolute incl. travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].pinion_center_z" valueReference="218" description="Pinion centre displacement z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].pinion_center_vx" valueReference="219" description="Pinion centre velocity x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[2].pinion_center_vz" valueReference="220" description="Pinion centre velocity z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].acc_z" valueReference="230" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].acc_x" valueReference="231" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="motor[2].acc_z" valueReference="232" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="motor[2].acc_x" valueReference="233" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_rail[2].normal_force" valueReference="234" description="Wheel-rail force on the wheelset (both wheels)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_rail[2].creep_force" valueReference="235" description="Wheel-rail force on the wheelset (both wheels)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].gear_force_x" valueReference="300" description="Mesh force on the gear centre (axle), x" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].gear_force_z" valueReference="301" description="Mesh force on the gear centre (axle), z" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].gear_torque" valueReference="302" description="Mesh torque on the wheelset, rolling direction" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].pinion_force_x" valueReference="303" description="Mesh force on the pinion centre (motor housing), x" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].pinion_force_z" valueReference="304" description="Mesh force on the pinion centre (motor housing), z" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].motor_torque" valueReference="310" description="Motor air-gap torque command (its reaction acts on the housing)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].gear_angle" valueReference="311" description="Gear (wheelset) angle, positive rolling forward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].gear_speed" valueReference="312" description="Gear (wheelset) spin speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].gear_center_x" valueReference="313" description="Gear centre (axle) displacement x, absolute incl. travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].gear_center_z" valueReference="314" description="Gear centre (axle) displacement z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].gear_center_vx" valueReference="315" description="Gear centre velocity x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].gear_center_vz" valueReference="316" description="Gear centre velocity z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].pinion_center_x" valueReference="317" description="Pinion centre (motor housing) displacement x, absolute incl. travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].pinion_center_z" valueReference="318" description="Pinion centre displacement z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].pinion_center_vx" valueReference="319" description="Pinion centre velocity x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[3].pinion_center_vz" valueReference="320" description="Pinion centre velocity z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].acc_z" valueReference="330" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].acc_x" valueReference="331" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="motor[3].acc_z" valueReference="332" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="motor[3].acc_x" valueReference="333" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_rail[3].normal_force" valueReference="334" description="Wheel-rail force on the wheelset (both wheels)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_rail[3].creep_force" valueReference="335" description="Wheel-rail force on the wheelset (both wheels)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].gear_force_x" valueReference="400" description="Mesh force on the gear centre (axle), x" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].gear_force_z" valueReference="401" description="Mesh force on the gear centre (axle), z" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].gear_torque" valueReference="402" description="Mesh torque on the wheelset, rolling direction" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].pinion_force_x" valueReference="403" description="Mesh force on the pinion centre (motor housing), x" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].pinion_force_z" valueReference="404" description="Mesh force on the pinion centre (motor housing), z" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].motor_torque" valueReference="410" description="Motor air-gap torque command (its reaction acts on the housing)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].gear_angle" valueReference="411" description="Gear (wheelset) angle, positive rolling forward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].gear_speed" valueReference="412" description="Gear (wheelset) spin speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].gear_center_x" valueReference="413" description="Gear centre (axle) displacement x, absolute incl. travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].gear_center_z" valueReference="414" description="Gear centre (axle) displacement z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].gear_center_vx" valueReference="415" description="Gear centre velocity x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].gear_center_vz" valueReference="416" description="Gear centre velocity z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].pinion_center_x" valueReference="417" description="Pinion centre (motor housing) displacement x, absolute incl. travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].pinion_center_z" valueReference="418" description="Pinion centre displacement z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].pinion_center_vx" valueReference="419" description="Pinion centre velocity x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="drive[4].pinion_center_vz" valueReference="420" description="Pinion centre velocity z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].acc_z" valueReference="430" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].acc_x" valueReference="431" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="motor[4].acc_z" valueReference="432" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="motor[4].acc_x" valueReference="433" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_rail[4].normal_force" valueReference="434" description="Wheel-rail force on the wheelset (both wheels)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_rail[4].creep_force" valueReference="435" description="Wheel-rail force on the wheelset (both wheels)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.acc_z" valueReference="1000" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.acc_x" valueReference="1001" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.acc_pitch" valueReference="1002" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie[1].acc_z" valueReference="1010" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie[1].acc_pitch" valueReference="1011" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie[2].acc_z" valueReference="1020" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="bogie[2].acc_pitch" valueReference="1021" description="Acceleration (at the current state and inputs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.speed" valueReference="1030" description="Car body speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.position" valueReference="1031" description="Car body position along the track" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_communication_step" valueReference="2000000000" description="Longest communication step fmi2DoStep accepts; a longer one is refused with fmi2Error (bounds the wall time of one call)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" start="1.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="" dependenciesKind=""/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="" dependenciesKind=""/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="27" dependencies="10" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="13" dependenciesKind="dependent"/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="" dependenciesKind=""/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="" dependenciesKind=""/>
      <Unknown index="47" dependencies="" dependenciesKind=""/>
      <Unknown index="48" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="49" dependencies="32" dependenciesKind="dependent"/>
      <Unknown index="50" dependencies="36" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies="35" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="" dependenciesKind=""/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="" dependenciesKind=""/>
      <Unknown index="65" dependencies="" dependenciesKind=""/>
      <Unknown index="66" dependencies="" dependenciesKind=""/>
      <Unknown index="67" dependencies="" dependenciesKind=""/>
      <Unknown index="68" dependencies="" dependenciesKind=""/>
      <Unknown index="69" dependencies="" dependenciesKind=""/>
      <Unknown index="70" dependencies="55" dependenciesKind="dependent"/>
      <Unknown index="71" dependencies="54" dependenciesKind="dependent"/>
      <Unknown index="72" dependencies="58" dependenciesKind="dependent"/>
      <Unknown index="73" dependencies="57" dependenciesKind="dependent"/>
      <Unknown index="74" dependencies="" dependenciesKind=""/>
      <Unknown index="75" dependencies="" dependenciesKind=""/>
      <Unknown index="81" dependencies="" dependenciesKind=""/>
      <Unknown index="82" dependencies="" dependenciesKind=""/>
      <Unknown index="83" dependencies="" dependenciesKind=""/>
      <Unknown index="84" dependencies="" dependenciesKind=""/>
      <Unknown index="85" dependencies="" dependenciesKind=""/>
      <Unknown index="86" dependencies="" dependenciesKind=""/>
      <Unknown index="87" dependencies="" dependenciesKind=""/>
      <Unknown index="88" dependencies="" dependenciesKind=""/>
      <Unknown index="89" dependencies="" dependenciesKind=""/>
      <Unknown index="90" dependencies="" dependenciesKind=""/>
      <Unknown index="91" dependencies="" dependenciesKind=""/>
      <Unknown index="92" dependencies="77" dependenciesKind="dependent"/>
      <Unknown index="93" dependencies="76" dependenciesKind="dependent"/>
      <Unknown index="94" dependencies="80" dependenciesKind="dependent"/>
      <Unknown index="95" dependencies="79" dependenciesKind="dependent"/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="" dependenciesKind=""/>
      <Unknown index="98" dependencies="" dependenciesKind=""/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="102" dependencies="" dependenciesKind=""/>
      <Unknown index="103" dependencies="" dependenciesKind=""/>
      <Unknown index="104" dependencies="" dependenciesKind=""/>
      <Unknown index="105" dependencies="" dependenciesKind=""/>
      <Unknown index="106" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="1 3 4 5 6 8 9 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="1 3 4 5 6 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 3 4 5 6 8 9 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="1 3 4 5 6 8 9 13" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 3 4 5 6 8 9 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 3 4 5 6 8 9 32" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 3 4 5 6 8 9 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 3 4 5 6 8 9 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 3 4 5 6 8 9 55" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 3 4 5 6 8 9 54" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="1 3 4 5 6 8 9 58" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1 3 4 5 6 8 9 57" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="1 3 4 5 6 8 9 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="1 3 4 5 6 8 9 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="1 3 4 5 6 8 9 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="1 3 4 5 6 8 9 79" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="1 3 4 5 6 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
