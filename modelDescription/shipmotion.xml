<?xml version="1.0" encoding="UTF-8"?>
<!--
  shipmotion FMU interface: the ship-motion generator of docs/MOTION.md (src/models/shipmotion/mod.rs) as an FMU,
  the one source of truth for its variables. build/main.rs reads this file, checks it and generates the
  value-reference table of src/models/shipmotion/fmu.rs; `helideck package` ships it unchanged as the FMU's
  modelDescription.xml. The outputs carry exactly the names, units and frames of helideck's inputs
  (modelDescription.xml), so that an SSP system connects ship.* and wind.* by name (docs/INTERFACE.md,
  "Second FMU and the system"). Value references are unique across all types.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="shipmotion"
  guid="87cdff01-4c2f-f847-24d7-52cc599fae11"
  description="Synthetic deck motion at a frigate's landing spot: Bretschneider sea of a NATO sea state, linear roll, pitch and heave responses, seeded random-phase superposition (the records of helideck motion), and the relative wind over the deck from a true wind and the ship's speed"
  version="0.1.0"
  generationTool="helideck (modelDescription/shipmotion.xml, checked by build/main.rs)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="shipmotion"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="kn" factor="1.9438444924406046"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="gn" factor="0.10197162129779283"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Instance life: instantiation, the seaway drawn, mode changes, state save and restore"/>
    <Category name="logStatusWarning" description="Calls that succeeded with a warning, and why (always sent)"/>
    <Category name="logStatusError" description="Refused calls: illegal call sequence, bad arguments, refused values, an internal fault caught at the C boundary (always sent)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments (verbose)"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stepSize="0.1"/>

  <ModelVariables>
    <!-- index 1 --><ScalarVariable name="sea.state" valueReference="0" causality="parameter" variability="fixed" initial="exact"
      description="NATO sea state (open-ocean table, Bales 1983; MOTION.md): the most probable significant wave height and peak period of sea states 2 to 8; 0 and 1 need both overrides below">
      <Integer start="5" min="0" max="8"/></ScalarVariable>
    <!-- index 2 --><ScalarVariable name="sea.significantWaveHeight" valueReference="1" causality="parameter" variability="fixed" initial="exact"
      description="Significant wave height Hs of the Bretschneider spectrum; 0 = the sea state's, > 0 overrides it. Declared range [0, 30] m, past any recorded sea">
      <Real unit="m" start="0" min="0" max="30"/></ScalarVariable>
    <!-- index 3 --><ScalarVariable name="sea.peakPeriod" valueReference="2" causality="parameter" variability="fixed" initial="exact"
      description="Spectral peak period Tp; 0 = the sea state's, > 0 overrides it. Declared range [0, 40] s">
      <Real unit="s" start="0" min="0" max="40"/></ScalarVariable>
    <!-- index 4 --><ScalarVariable name="sea.seed" valueReference="3" causality="parameter" variability="fixed" initial="exact"
      description="Random seed of the phases and frequencies: the same seed gives the same record as `helideck motion --seed`">
      <Integer start="1" min="0" max="2147483647"/></ScalarVariable>
    <!-- index 5 --><ScalarVariable name="ship.headingToWaves" valueReference="4" causality="parameter" variability="fixed" initial="exact"
      description="Wave heading relative to the bow, beta (MOTION.md): pi = head seas, pi/2 = beam seas from port, 0 = following seas. Declared range +-720 deg">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966" min="-12.566370614359172" max="12.566370614359172"/></ScalarVariable>
    <!-- index 6 --><ScalarVariable name="ship.speed" valueReference="5" causality="parameter" variability="fixed" initial="exact"
      description="Ship speed through the water (15 kt: the frigate data file's value, src/models/shipmotion/data/frigate.toml). Declared range [0, 60] kt, as `helideck motion --speed-kt`">
      <Real unit="m/s" displayUnit="kn" start="7.7166667" min="0" max="30.866666666666667"/></ScalarVariable>
    <!-- index 7 --><ScalarVariable name="wind.trueSpeed" valueReference="6" causality="parameter" variability="tunable" initial="exact"
      description="True wind speed. Declared range [0, 150] m/s, so that the relative wind stays within helideck's wind.speed range">
      <Real unit="m/s" displayUnit="kn" start="0" min="0" max="150"/></ScalarVariable>
    <!-- index 8 --><ScalarVariable name="wind.trueDirection" valueReference="7" causality="parameter" variability="tunable" initial="exact"
      description="Direction the true wind comes from, measured from the ship's heading (bow); positive toward port. Declared range +-720 deg">
      <Real unit="rad" displayUnit="deg" start="0" min="-12.566370614359172" max="12.566370614359172"/></ScalarVariable>
    <!-- index 9 --><ScalarVariable name="ship.roll" valueReference="8" causality="output" variability="continuous" initial="calculated"
      description="Deck roll angle phi at the landing spot; positive = starboard side down (helideck's input of the same name)">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 10 --><ScalarVariable name="ship.pitch" valueReference="9" causality="output" variability="continuous" initial="calculated"
      description="Deck pitch angle theta; positive = bow down (helideck's input of the same name)">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 11 --><ScalarVariable name="ship.rollRate" valueReference="10" causality="output" variability="continuous" initial="calculated"
      description="Roll rate d phi / dt, analytic derivative of the wave components">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- index 12 --><ScalarVariable name="ship.pitchRate" valueReference="11" causality="output" variability="continuous" initial="calculated"
      description="Pitch rate d theta / dt, analytic derivative of the wave components">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- index 13 --><ScalarVariable name="ship.rollAccel" valueReference="12" causality="output" variability="continuous" initial="calculated"
      description="Roll acceleration, analytic second derivative of the wave components">
      <Real unit="rad/s2" displayUnit="deg/s2"/></ScalarVariable>
    <!-- index 14 --><ScalarVariable name="ship.pitchAccel" valueReference="13" causality="output" variability="continuous" initial="calculated"
      description="Pitch acceleration, analytic second derivative of the wave components">
      <Real unit="rad/s2" displayUnit="deg/s2"/></ScalarVariable>
    <!-- index 15 --><ScalarVariable name="ship.accelX" valueReference="14" causality="output" variability="continuous" initial="calculated"
      description="Linear acceleration of the landing spot along deck x (forward), gravity excluded (helideck's input with the spot as the measurement point)">
      <Real unit="m/s2" displayUnit="gn"/></ScalarVariable>
    <!-- index 16 --><ScalarVariable name="ship.accelY" valueReference="15" causality="output" variability="continuous" initial="calculated"
      description="Linear acceleration of the landing spot along deck y (to port), gravity excluded">
      <Real unit="m/s2" displayUnit="gn"/></ScalarVariable>
    <!-- index 17 --><ScalarVariable name="ship.accelZ" valueReference="16" causality="output" variability="continuous" initial="calculated"
      description="Linear acceleration of the landing spot along deck z (up), gravity excluded">
      <Real unit="m/s2" displayUnit="gn"/></ScalarVariable>
    <!-- index 18 --><ScalarVariable name="wind.speed" valueReference="17" causality="output" variability="continuous" initial="calculated"
      description="Relative wind speed over the deck: the true wind less the ship's own motion through the air">
      <Real unit="m/s" displayUnit="kn"/></ScalarVariable>
    <!-- index 19 --><ScalarVariable name="wind.direction" valueReference="18" causality="output" variability="continuous" initial="calculated"
      description="Direction the relative wind comes from, from the bow, positive toward port, in (-pi, pi] (0 in calm air at rest)">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
