<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="GearTransmission" guid="{211e8010-c6cb-259d-2e68-476dc30081b9}" description="One locomotive traction drive unit: rotor and pinion meshing with the axle gear, cracked-tooth TVMS, backlash and mesh damping" version="0.1.0" license="MIT" generationTool="locogear 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="GearTransmission" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="8" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="GPa" factor="1e-9"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="CrackProfile" description="Crack depth along the face width (Chen &amp; Shao 2011)">
      <Enumeration>
        <Item name="uniform" value="0" description="q0 over the cracked length"/>
        <Item name="parabolic" value="1" description="q0 sqrt(1 - z / Lc)"/>
        <Item name="linear" value="2" description="q0 (1 - z / Lc)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Why a call returned fmi2Error (always logged)"/>
    <Category name="logStatusWarning" description="Warnings of the FMU and its model"/>
    <Category name="logCalls" description="Every fmi2 function call with its arguments"/>
    <Category name="logModel" description="Information messages of the model"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.0001"/>
  <ModelVariables>
    <ScalarVariable name="motor_torque" valueReference="0" description="Motor air-gap torque on the rotor, positive driving forward" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_angle" valueReference="1" description="Gear (wheelset) angle, positive rolling forward" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_speed" valueReference="2" description="Gear (wheelset) spin speed" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_center_x" valueReference="3" description="Gear centre (axle) displacement x (forward)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_center_z" valueReference="4" description="Gear centre displacement z (up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_center_vx" valueReference="5" description="Gear centre velocity x" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_center_vz" valueReference="6" description="Gear centre velocity z" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_center_x" valueReference="7" description="Pinion centre (motor housing at the pinion) displacement x" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_center_z" valueReference="8" description="Pinion centre displacement z" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_center_vx" valueReference="9" description="Pinion centre velocity x" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_center_vz" valueReference="10" description="Pinion centre velocity z" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_force_x" valueReference="100" description="Force of the pinion on the gear centre, x: F n_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="gear_force_z" valueReference="101" description="Force of the pinion on the gear centre, z: F n_z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="gear_torque" valueReference="102" description="Torque of the mesh on the wheelset in its rolling direction: r_b2 F" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_force_x" valueReference="103" description="Force of the gear on the pinion centre (motor housing), x: -F n_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_force_z" valueReference="104" description="Force of the gear on the pinion centre (motor housing), z: -F n_z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_force" valueReference="105" description="Mesh force along the line of action F = k f(delta) + c_m delta'" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_stiffness" valueReference="106" description="Time-varying mesh stiffness k at the current pinion angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dte" valueReference="107" description="Dynamic transmission error delta along the line of action" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_angle" valueReference="108" description="Pinion (rotor) angle, 0 at the start of engagement of tooth 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_speed" valueReference="109" description="Pinion (rotor) speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="gear.module" valueReference="200" description="Module m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0001" max="0.1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="gear.pressure_angle" valueReference="201" description="Pressure angle alpha0 (reference 20 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="gear.addendum_coeff" valueReference="202" description="Addendum coefficient ha* (addendum ha* m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear.dedendum_coeff" valueReference="203" description="Dedendum coefficient hf* (must equal ha* + c*)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="gear.clearance_coeff" valueReference="204" description="Tip clearance coefficient c*" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="gear.fillet_radius_coeff" valueReference="205" description="Root fillet radius coefficient rho_f*" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.38"/>
    </ScalarVariable>
    <ScalarVariable name="gear.face_width" valueReference="206" description="Face width L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1.0" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="gear.youngs_modulus" valueReference="207" description="Young's modulus E of both wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="GPa" min="0.0" start="206000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear.poisson_ratio" valueReference="208" description="Poisson's ratio" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.5" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="gear.pinion_bore_radius" valueReference="209" description="Bore (hub) radius of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" start="0.045"/>
    </ScalarVariable>
    <ScalarVariable name="gear.gear_bore_radius" valueReference="210" description="Bore (hub) radius of the gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" start="0.11"/>
    </ScalarVariable>
    <ScalarVariable name="gear.pinion_teeth" valueReference="300" description="Teeth of the pinion z1 (motor side)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="23"/>
    </ScalarVariable>
    <ScalarVariable name="gear.gear_teeth" valueReference="301" description="Teeth of the gear z2 (axle side)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="120"/>
    </ScalarVariable>
    <ScalarVariable name="crack.depth" valueReference="220" description="Root crack depth q0 at the deepest face (0 = healthy); must stay below h_c / sin(nu)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="INF" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="crack.angle" valueReference="221" description="Angle nu between the crack and the tooth centre line, in (0, pi/2] (reference 45 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="crack.length" valueReference="222" description="Cracked length along the face width as a fraction of it, in (0, 1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="crack.profile" valueReference="302" description="Crack depth along the face width: 0 uniform, 1 parabolic q0 sqrt(1 - z/Lc), 2 linear q0 (1 - z/Lc)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="CrackProfile" min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="crack.tooth" valueReference="303" description="Index of the cracked pinion tooth, 0..z1-1 (tooth c engages at pinion angle 2 pi c / z1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="999" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_inertia" valueReference="230" description="Rotor inertia with the pinion I_r (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_side_inertia" valueReference="231" description="Gear-side inertia I_g (wheelset spin with the gear) for the mesh damping (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="120.0"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_damping_ratio" valueReference="232" description="Mesh damping ratio zeta in c_m = 2 zeta sqrt(k_mean m_e)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.07"/>
    </ScalarVariable>
    <ScalarVariable name="backlash" valueReference="233" description="Total backlash 2b along the line of action" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.002" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="line_of_centres" valueReference="234" description="Angle of the line of centres from +x towards +z (0: motor ahead of the axle, level)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="table.points_per_mesh" valueReference="304" description="TVMS table points per mesh period, in [64, 100000] (64 keeps the mean within 1 %)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="64" max="100000" start="256"/>
    </ScalarVariable>
    <ScalarVariable name="table.slices" valueReference="305" description="Strips across the face width for the crack, in [1, 10000]" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="240" description="Longest internal integration step (default: the locomotive solver's reference step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-8" max="0.001" start="2e-5"/>
    </ScalarVariable>
    <ScalarVariable name="max_communication_step" valueReference="2000000000" description="Longest communication step fmi2DoStep accepts; a longer one is refused with fmi2Error (bounds the wall time of one call)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" start="1.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="12" dependencies="2 3 4 5 6 7 8 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="2 3 4 5 6 7 8 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="2 3 4 5 6 7 8 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="2 3 4 5 6 7 8 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="2 3 4 5 6 7 8 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="2 3 4 5 6 7 8 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="2 4 5 8 9" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="12" dependencies="1 2 4 5 6 7 8 9 10 11 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="1 2 4 5 6 7 8 9 10 11 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 4 5 6 7 8 9 10 11 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 4 5 6 7 8 9 10 11 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1 2 4 5 6 7 8 9 10 11 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 2 4 5 6 7 8 9 10 11 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="1 2 4 5 8 9 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 43 44 45 46" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 43 45 46" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="1 2 4 5 8 9 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 43 44 45 46" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="3 33 34" dependenciesKind="dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
