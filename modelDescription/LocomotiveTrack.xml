<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="LocomotiveTrack" guid="{98bdecd6-d1d8-3a7d-aa73-dd81a6e3cef1}" description="Bo-Bo locomotive on Zhai's ballasted track with rail irregularity; the four traction drives are external (drive[k] connectors)" version="0.1.0" license="MIT" generationTool="locogear 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="LocomotiveTrack" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="2" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4"/>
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
      <Real unit="m/s" displayUnit="km/h" min="0.2777777777777778" max="111.11111111111111" start="27.77777777777778"/>
    </ScalarVariable>
    <ScalarVariable name="traction.target_speed" valueReference="2" description="Target speed of the speed controller (default 27.78 m/s = 100 km/h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0.0" max="111.11111111111111" start="27.77777777777778"/>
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
    <ScalarVariable name="vehicle.carbody_mass" valueReference="10" description="Car body mass (default 59,364 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1000.0" max="500000.0" start="59364.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.carbody_pitch_inertia" valueReference="11" description="Car body pitch inertia about its centre of gravity (default 1.723e6 kg.m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1000.0" max="100000000.0" start="1723000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bogie_mass" valueReference="12" description="Bogie frame mass (default 5,631 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="100.0" max="100000.0" start="5631.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bogie_pitch_inertia" valueReference="13" description="Bogie frame pitch inertia (default 9,487 kg.m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="10.0" max="1000000.0" start="9487.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelset_mass" valueReference="14" description="Wheelset mass, gear included (default 1,844 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="100.0" max="20000.0" start="1844.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelset_spin_inertia" valueReference="15" description="Wheelset spin inertia, gear included (default 120 kg.m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000.0" start="120.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.motor_mass" valueReference="16" description="Traction motor housing mass, rotor included (default 2,800 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="10.0" max="20000.0" start="2800.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.motor_pitch_inertia" valueReference="17" description="Motor housing pitch inertia about its centre of gravity (default 300 kg.m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1.0" max="10000.0" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.half_bogie_spacing" valueReference="18" description="Half distance between the bogie centres l_c (default 5.73 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="20.0" start="5.73"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.half_wheelbase" valueReference="19" description="Half wheelbase of a bogie l_w (default 1.50 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.3" max="5.0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheel_radius" valueReference="20" description="Wheel rolling radius R, of the bodies and of the contact (default 0.625 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="2.0" start="0.625"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary_vertical_stiffness" valueReference="21" description="Primary vertical stiffness per wheelset (default 4.8e6 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="10000.0" max="10000000000.0" start="4800000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary_vertical_damping" valueReference="22" description="Primary vertical damping per wheelset (default 6.0e4 N.s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="60000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary_longitudinal_stiffness" valueReference="23" description="Primary longitudinal (axle-box positioning) stiffness per wheelset (default 2.0e7 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="10000.0" max="10000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary_longitudinal_damping" valueReference="24" description="Primary longitudinal damping per wheelset (default 2.0e4 N.s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary_vertical_stiffness" valueReference="25" description="Secondary vertical stiffness per bogie (default 1.77e6 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="10000.0" max="10000000000.0" start="1770000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary_vertical_damping" valueReference="26" description="Secondary vertical damping per bogie (default 9.0e4 N.s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="90000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary_longitudinal_stiffness" valueReference="27" description="Secondary longitudinal (traction rod) stiffness per bogie (default 1.0e7 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="10000.0" max="10000000000.0" start="10000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary_longitudinal_damping" valueReference="28" description="Secondary longitudinal (traction rod bush) damping per bogie (default 5.0e4 N.s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="50000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.nose_stiffness" valueReference="29" description="Motor nose (suspension link) vertical stiffness (default 5.0e6 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="10000.0" max="10000000000.0" start="5000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.nose_damping" valueReference="30" description="Motor nose damping (default 2.0e4 N.s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bearing_stiffness" valueReference="31" description="Motor suspension bearing stiffness at the axle, x and z (default 1.0e9 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="100000.0" max="100000000000.0" start="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bearing_damping" valueReference="32" description="Motor suspension bearing damping, x and z (default 2.0e4 N.s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.carbody_cg_height" valueReference="33" description="Height of the car body centre of gravity above the rail (default 1.95 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="5.0" start="1.95"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bogie_cg_height" valueReference="34" description="Height of the bogie frame centre of gravity above the rail (default 0.80 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="3.0" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.traction_rod_height" valueReference="35" description="Height of the traction rods above the rail (default 0.60 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="3.0" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.coupler_height" valueReference="36" description="Height of the coupler above the rail (default 0.88 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="3.0" start="0.88"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.coupler_behind_cg" valueReference="37" description="Distance of the rear coupler behind the car body centre of gravity (default 10.5 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="30.0" start="10.5"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.motor_cg_from_axle" valueReference="38" description="Motor centre of gravity from the axle along the line of centres (default 0.40 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="3.0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.nose_from_axle" valueReference="39" description="Motor nose from the axle along the line of centres; beyond the gear centre distance, below the wheelbase (default 0.95 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="5.0" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="track.rail_youngs_modulus" valueReference="40" description="Young's modulus of the rail steel (default 2.059e11 Pa)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="10000000000.0" max="1000000000000.0" start="205900000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.rail_second_moment" valueReference="41" description="Second moment of area of the rail section (default 3.217e-5 m4, 60 kg/m rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4" min="1e-7" max="0.001" start="3.217e-5"/>
    </ScalarVariable>
    <ScalarVariable name="track.rail_mass_per_length" valueReference="42" description="Rail mass per unit length (default 60.64 kg/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="10.0" max="200.0" start="60.64"/>
    </ScalarVariable>
    <ScalarVariable name="track.sleeper_spacing" valueReference="43" description="Sleeper spacing (default 0.6 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.3" max="1.5" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="track.sleeper_mass" valueReference="44" description="Sleeper mass carried by one rail, half a sleeper (default 125.5 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="10.0" max="1000.0" start="125.5"/>
    </ScalarVariable>
    <ScalarVariable name="track.pad_stiffness" valueReference="45" description="Rail pad and fastening vertical stiffness (default 6.5e7 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000000.0" max="10000000000.0" start="65000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.pad_damping" valueReference="46" description="Rail pad vertical damping (default 7.5e4 N.s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="75000.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.ballast_mass" valueReference="47" description="Vibrating ballast mass under one sleeper end (default 531.4 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="10.0" max="5000.0" start="531.4"/>
    </ScalarVariable>
    <ScalarVariable name="track.ballast_stiffness" valueReference="48" description="Ballast vertical stiffness (default 1.3775e8 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000000.0" max="10000000000.0" start="137750000.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.ballast_damping" valueReference="49" description="Ballast vertical damping (default 5.88e4 N.s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="58800.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.ballast_shear_stiffness" valueReference="50" description="Shear stiffness between neighbouring ballast blocks, 0 for none (default 7.84e7 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="78400000.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.ballast_shear_damping" valueReference="51" description="Shear damping between neighbouring ballast blocks (default 8.0e4 N.s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="80000.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.subgrade_stiffness" valueReference="52" description="Subgrade stiffness under one ballast block (default 7.75e7 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1000000.0" max="10000000000.0" start="77500000.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.subgrade_damping" valueReference="53" description="Subgrade damping under one ballast block (default 3.115e4 N.s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="31150.0"/>
    </ScalarVariable>
    <ScalarVariable name="track.window_attenuation" valueReference="54" description="Moving window only: amplitude left of a rail wave after its round trip to the window's end, which sets the window's margins (default 1e-3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" max="0.5" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="contact.rail_head_transverse_radius" valueReference="60" description="Transverse radius of the rail head crown (default 0.3 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="10.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="contact.youngs_modulus" valueReference="61" description="Young's modulus of wheel and rail steel in the Hertz contact (default 2.059e11 Pa)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="10000000000.0" max="1000000000000.0" start="205900000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.poisson_ratio" valueReference="62" description="Poisson's ratio of wheel and rail steel (default 0.3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.5" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="contact.adhesion_coefficient" valueReference="63" description="Adhesion coefficient mu of the creep force limit mu N (default 0.3, dry rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="contact.creep_reference_speed" valueReference="64" description="Speed that regularises the creepage denominator near standstill (default 1 m/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0.001" max="10.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="contact.contacts_per_wheelset" valueReference="65" description="Wheel-rail contacts lumped into one wheelset: 2 (both wheels, default) or 1 (half vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="drive.reaction_from_input" valueReference="66" description="Motor-torque reaction on each housing: 0 (default) from the torque command drive[k].motor_torque (a GearTransmission driven by that command); 1 from the input drive[k].airgap_torque (the air-gap torque of an external motor model such as TractionMotor, with its lag and ripple)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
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
    <ScalarVariable name="drive[1].airgap_torque" valueReference="105" description="Air-gap torque of an external motor model (TractionMotor airgap_torque); its reaction acts on the housing when drive.reaction_from_input = 1, else unused" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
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
    <ScalarVariable name="wheel_rail[1].wheel_load" valueReference="134" description="Wheel-rail force on the wheelset (both wheels)" causality="output" variability="continuous" initial="calculated">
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
    <ScalarVariable name="drive[2].airgap_torque" valueReference="205" description="Air-gap torque of an external motor model (TractionMotor airgap_torque); its reaction acts on the housing when drive.reaction_from_input = 1, else unused" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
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
    <ScalarVariable name="wheel_rail[2].wheel_load" valueReference="234" description="Wheel-rail force on the wheelset (both wheels)" causality="output" variability="continuous" initial="calculated">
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
    <ScalarVariable name="drive[3].airgap_torque" valueReference="305" description="Air-gap torque of an external motor model (TractionMotor airgap_torque); its reaction acts on the housing when drive.reaction_from_input = 1, else unused" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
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
    <ScalarVariable name="wheel_rail[3].wheel_load" valueReference="334" description="Wheel-rail force on the wheelset (both wheels)" causality="output" variability="continuous" initial="calculated">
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
    <ScalarVariable name="drive[4].airgap_torque" valueReference="405" description="Air-gap torque of an external motor model (TractionMotor airgap_torque); its reaction acts on the housing when drive.reaction_from_input = 1, else unused" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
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
    <ScalarVariable name="wheel_rail[4].wheel_load" valueReference="434" description="Wheel-rail force on the wheelset (both wheels)" causality="output" variability="continuous" initial="calculated">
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
      <Real unit="m/s" displayUnit="km/h"/>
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
      <Unknown index="68" dependencies="" dependenciesKind=""/>
      <Unknown index="69" dependencies="" dependenciesKind=""/>
      <Unknown index="70" dependencies="" dependenciesKind=""/>
      <Unknown index="71" dependencies="" dependenciesKind=""/>
      <Unknown index="72" dependencies="" dependenciesKind=""/>
      <Unknown index="73" dependencies="" dependenciesKind=""/>
      <Unknown index="74" dependencies="" dependenciesKind=""/>
      <Unknown index="75" dependencies="" dependenciesKind=""/>
      <Unknown index="76" dependencies="" dependenciesKind=""/>
      <Unknown index="77" dependencies="" dependenciesKind=""/>
      <Unknown index="78" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="63" dependenciesKind="dependent"/>
      <Unknown index="80" dependencies="62" dependenciesKind="dependent"/>
      <Unknown index="81" dependencies="66" dependenciesKind="dependent"/>
      <Unknown index="82" dependencies="65" dependenciesKind="dependent"/>
      <Unknown index="83" dependencies="" dependenciesKind=""/>
      <Unknown index="84" dependencies="" dependenciesKind=""/>
      <Unknown index="91" dependencies="" dependenciesKind=""/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="" dependenciesKind=""/>
      <Unknown index="94" dependencies="" dependenciesKind=""/>
      <Unknown index="95" dependencies="" dependenciesKind=""/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="" dependenciesKind=""/>
      <Unknown index="98" dependencies="" dependenciesKind=""/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="102" dependencies="86" dependenciesKind="dependent"/>
      <Unknown index="103" dependencies="85" dependenciesKind="dependent"/>
      <Unknown index="104" dependencies="89" dependenciesKind="dependent"/>
      <Unknown index="105" dependencies="88" dependenciesKind="dependent"/>
      <Unknown index="106" dependencies="" dependenciesKind=""/>
      <Unknown index="107" dependencies="" dependenciesKind=""/>
      <Unknown index="114" dependencies="" dependenciesKind=""/>
      <Unknown index="115" dependencies="" dependenciesKind=""/>
      <Unknown index="116" dependencies="" dependenciesKind=""/>
      <Unknown index="117" dependencies="" dependenciesKind=""/>
      <Unknown index="118" dependencies="" dependenciesKind=""/>
      <Unknown index="119" dependencies="" dependenciesKind=""/>
      <Unknown index="120" dependencies="" dependenciesKind=""/>
      <Unknown index="121" dependencies="" dependenciesKind=""/>
      <Unknown index="122" dependencies="" dependenciesKind=""/>
      <Unknown index="123" dependencies="" dependenciesKind=""/>
      <Unknown index="124" dependencies="" dependenciesKind=""/>
      <Unknown index="125" dependencies="109" dependenciesKind="dependent"/>
      <Unknown index="126" dependencies="108" dependenciesKind="dependent"/>
      <Unknown index="127" dependencies="112" dependenciesKind="dependent"/>
      <Unknown index="128" dependencies="111" dependenciesKind="dependent"/>
      <Unknown index="129" dependencies="" dependenciesKind=""/>
      <Unknown index="130" dependencies="" dependenciesKind=""/>
      <Unknown index="137" dependencies="" dependenciesKind=""/>
      <Unknown index="138" dependencies="" dependenciesKind=""/>
      <Unknown index="139" dependencies="" dependenciesKind=""/>
      <Unknown index="140" dependencies="" dependenciesKind=""/>
      <Unknown index="141" dependencies="" dependenciesKind=""/>
      <Unknown index="142" dependencies="" dependenciesKind=""/>
      <Unknown index="143" dependencies="" dependenciesKind=""/>
      <Unknown index="144" dependencies="" dependenciesKind=""/>
      <Unknown index="145" dependencies="" dependenciesKind=""/>
      <Unknown index="146" dependencies="" dependenciesKind=""/>
      <Unknown index="147" dependencies="" dependenciesKind=""/>
      <Unknown index="148" dependencies="132" dependenciesKind="dependent"/>
      <Unknown index="149" dependencies="131" dependenciesKind="dependent"/>
      <Unknown index="150" dependencies="135" dependenciesKind="dependent"/>
      <Unknown index="151" dependencies="134" dependenciesKind="dependent"/>
      <Unknown index="152" dependencies="" dependenciesKind=""/>
      <Unknown index="153" dependencies="" dependenciesKind=""/>
      <Unknown index="154" dependencies="" dependenciesKind=""/>
      <Unknown index="155" dependencies="" dependenciesKind=""/>
      <Unknown index="156" dependencies="" dependenciesKind=""/>
      <Unknown index="157" dependencies="" dependenciesKind=""/>
      <Unknown index="158" dependencies="" dependenciesKind=""/>
      <Unknown index="159" dependencies="" dependenciesKind=""/>
      <Unknown index="160" dependencies="" dependenciesKind=""/>
      <Unknown index="161" dependencies="" dependenciesKind=""/>
      <Unknown index="162" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="68" dependencies="1 2 3 7 20" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="" dependenciesKind=""/>
      <Unknown index="70" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="74" dependencies="" dependenciesKind=""/>
      <Unknown index="75" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="78" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="1 2 3 7 20" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="97" dependencies="" dependenciesKind=""/>
      <Unknown index="98" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="102" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 86" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 85" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 88" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="1 2 3 7 20" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="" dependenciesKind=""/>
      <Unknown index="116" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="120" dependencies="" dependenciesKind=""/>
      <Unknown index="121" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="124" dependencies="" dependenciesKind=""/>
      <Unknown index="125" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 109" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 108" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 112" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 111" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="1 2 3 7 20" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="" dependenciesKind=""/>
      <Unknown index="139" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="143" dependencies="" dependenciesKind=""/>
      <Unknown index="144" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="147" dependencies="" dependenciesKind=""/>
      <Unknown index="148" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 132" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 131" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 135" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="162" dependencies="1 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
