<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TractionMotor" guid="{15d748dd-f668-e279-647a-e7c0b99c1ec5}" description="Inverter-fed traction motor: rated characteristic, torque-control lag, 6th and 12th harmonic pulsating torque (locogear)" version="0.1.0" license="MIT" generationTool="locogear 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TractionMotor" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="0.1" stepSize="2e-5"/>
  <ModelVariables>
    <ScalarVariable name="torque_demand" valueReference="0" description="Torque demand T* (LocomotiveTrack drive[k].motor_torque)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed" valueReference="1" description="Rotor speed omega_r (GearTransmission pinion_speed)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="airgap_torque" valueReference="100" description="Air-gap torque T_e = T (1 + a6 sin 6 theta_s + a12 sin 12 theta_s), into GearTransmission motor_torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="stator_frequency" valueReference="101" description="Stator (electrical) frequency f_s = p omega_r / (2 pi) + f_sl T / T_max" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="power" valueReference="102" description="Air-gap power T_e 2 pi f_s / p (electrical power across the gap, stator losses neglected)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="torque_limit" valueReference="103" description="Torque limit of the characteristic P / max(|omega_r|, omega_b) at the rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.rated_power" valueReference="200" description="Rated power P per motor: constant power above the base speed (default 1.2 MW)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" min="1000.0" max="20000000.0" start="1200000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor.base_speed" valueReference="201" description="Base rotor speed omega_b, end of the constant-torque range T_max = P / omega_b (default 139.13 rad/s: 60 km/h; T_max = 8625 N.m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="1.0" max="2000.0" start="139.13043478260872"/>
    </ScalarVariable>
    <ScalarVariable name="control.time_constant" valueReference="202" description="Time constant tau of the closed-loop torque control, a first-order lag (default 5e-3 s; lower limit 1e-6 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1.0" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="motor.slip_frequency" valueReference="203" description="Slip frequency f_sl at the maximum torque; f_sl T / T_max at torque T (default 1.5 Hz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" max="20.0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="inverter.ripple_6" valueReference="204" description="Amplitude a6 of the pulsating torque at 6 f_s, a fraction of the mean torque (default 0.03)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.5" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="inverter.ripple_12" valueReference="205" description="Amplitude a12 of the pulsating torque at 12 f_s, a fraction of the mean torque (default 0.015)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.5" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="motor.pole_pairs" valueReference="300" description="Pole pairs p (default 2, a four-pole motor)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="12" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="max_communication_step" valueReference="2000000000" description="Longest communication step fmi2DoStep accepts; a longer one is refused with fmi2Error (bounds the wall time of one call)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" start="1.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="4" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="5" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="6" dependencies="2" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
