<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator" guid="{346f9be9-2e94-4d9f-d970-3849b76e7363}" description="Damped mass-spring oscillator driven by an input force (reference test FMU of the locogear FMI layer)" version="0.1.0" license="MIT" generationTool="locogear 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Oscillator" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="force" valueReference="0" description="Force F on the mass" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="body.position" valueReference="1" description="Position x of the mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.velocity" valueReference="2" description="Velocity x' of the mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.acceleration" valueReference="3" description="Acceleration x'' = (F - c x' - k x) / m" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.mass" valueReference="10" description="Mass m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="spring.stiffness" valueReference="11" description="Spring stiffness k" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.damping" valueReference="12" description="Viscous damping c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.position" valueReference="13" description="Position at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial.velocity" valueReference="14" description="Velocity at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="15" description="Longest internal Runge-Kutta step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="max_communication_step" valueReference="2000000000" description="Longest communication step fmi2DoStep accepts; a longer one is refused with fmi2Error (bounds the wall time of one call)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" start="1.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="" dependenciesKind=""/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="1" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="8" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="4" dependencies="1 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
