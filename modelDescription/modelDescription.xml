<?xml version="1.0" encoding="UTF-8"?>
<!--
  helideck FMU interface for the built-in Kaman SH-2F (src/models/helideck/data/sh2f.toml): the one source of truth
  for its variables. build/main.rs reads this file, checks it and generates the default value-reference
  table of src/fmi; src/models/helideck/fmu/table.rs derives the table of any aircraft file from it (gear and lashing
  variables named after the file's), and src/models/helideck/fmu/description.rs writes this text for any aircraft:
  tests/fmu_aircraft.rs proves that this file is, byte for byte, what it writes for sh2f.toml (the part
  before ModelVariables is kept as written here, but for the modelName, guid and description, which
  follow the aircraft; another aircraft's file gets a header comment of its own). Names, units and signs
  follow docs/INTERFACE.md; frames and signs are those of docs/MODEL.md section 2 (x forward, y to port,
  z up; deck roll positive starboard side down, deck pitch positive bow down). Value references are
  unique across all types.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Kaman SH-2F Seasprite"
  guid="9fa7218d-a401-8db2-b9dc-3606b9f9f7a4"
  description="Helicopter on 3 linear-spring landing-gear contact points (right, left, tail) on a rolling, pitching, accelerating ship deck in a steady wind, optionally lashed; quasi-steady (model.mode = 1: the equilibrium for each step's inputs) or dynamic (model.mode = 2: its 6-DOF motion over the deck through time): wheel loads, attitude on the gear, slide and wheel-lift-off flags, margins and limit roll angles, lashing tensions. Aircraft: Kaman SH-2F Seasprite, 12,800 lb mission gross weight"
  version="0.1.0"
  generationTool="helideck (src/models/helideck/fmu/description.rs from the aircraft data file; checked by build/main.rs)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="helideck"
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
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="kn" factor="1.9438444924406046"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="gn" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="lbf" factor="0.22480894309971047"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Instance life: instantiation, mode changes, state save and restore, status changes (slide, lift-off) between steps"/>
    <Category name="logStatusWarning" description="Calls that succeeded with a warning, and why (always sent)"/>
    <Category name="logStatusError" description="Refused calls: illegal call sequence, bad arguments, refused values, failed steps, an internal fault caught at the C boundary (always sent)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments (verbose)"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stepSize="0.3333333333333333"/>

  <ModelVariables>
    <!-- Inputs: held over each communication step (ship motion at the motion-measurement point, wind, collective) -->
    <!-- index 1 --><ScalarVariable name="ship.roll" valueReference="0" causality="input" variability="continuous"
      description="Deck roll angle phi; positive = starboard side down. Declared range +-90 deg: beyond it the deck is on its side; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="rad" displayUnit="deg" start="0" min="-1.5707963267948966" max="1.5707963267948966"/></ScalarVariable>
    <!-- index 2 --><ScalarVariable name="ship.pitch" valueReference="1" causality="input" variability="continuous"
      description="Deck pitch angle theta (applied before roll); positive = bow down. Declared range +-90 deg: beyond it the deck is on end; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="rad" displayUnit="deg" start="0" min="-1.5707963267948966" max="1.5707963267948966"/></ScalarVariable>
    <!-- index 3 --><ScalarVariable name="ship.rollRate" valueReference="2" causality="input" variability="continuous"
      description="Deck roll rate; positive = rolling toward starboard side down (ignored when ship.differentiateAngles). Declared range +-2 rad/s (115 deg/s), ten times a frigate's largest; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="rad/s" displayUnit="deg/s" start="0" min="-2" max="2"/></ScalarVariable>
    <!-- index 4 --><ScalarVariable name="ship.pitchRate" valueReference="3" causality="input" variability="continuous"
      description="Deck pitch rate; positive = pitching bow down (ignored when ship.differentiateAngles). Declared range +-2 rad/s (115 deg/s), ten times a frigate's largest; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="rad/s" displayUnit="deg/s" start="0" min="-2" max="2"/></ScalarVariable>
    <!-- index 5 --><ScalarVariable name="ship.rollAccel" valueReference="4" causality="input" variability="continuous"
      description="Deck roll acceleration; positive = toward starboard side down (ignored when ship.differentiateAngles). Declared range +-20 rad/s2, far past a ship's; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0" min="-20" max="20"/></ScalarVariable>
    <!-- index 6 --><ScalarVariable name="ship.pitchAccel" valueReference="5" causality="input" variability="continuous"
      description="Deck pitch acceleration; positive = toward bow down (ignored when ship.differentiateAngles). Declared range +-20 rad/s2, far past a ship's; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0" min="-20" max="20"/></ScalarVariable>
    <!-- index 7 --><ScalarVariable name="ship.accelX" valueReference="6" causality="input" variability="continuous"
      description="Deck linear acceleration along deck x at the motion-measurement point, gravity excluded; positive = forward. Declared range +-5 g; a deck sees below 1 g in any sea; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="m/s2" displayUnit="gn" start="0" min="-49.033249999999995" max="49.033249999999995"/></ScalarVariable>
    <!-- index 8 --><ScalarVariable name="ship.accelY" valueReference="7" causality="input" variability="continuous"
      description="Deck linear acceleration along deck y at the motion-measurement point, gravity excluded; positive = to port (throws the helicopter toward starboard). Declared range +-5 g; a deck sees below 1 g in any sea; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="m/s2" displayUnit="gn" start="0" min="-49.033249999999995" max="49.033249999999995"/></ScalarVariable>
    <!-- index 9 --><ScalarVariable name="ship.accelZ" valueReference="8" causality="input" variability="continuous"
      description="Deck linear acceleration along deck z at the motion-measurement point, gravity excluded; positive = up (presses the helicopter onto the deck). Declared range +-5 g; a deck sees below 1 g in any sea (at -1 g the helicopter is weightless: status 3); a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="m/s2" displayUnit="gn" start="0" min="-49.033249999999995" max="49.033249999999995"/></ScalarVariable>
    <!-- index 10 --><ScalarVariable name="wind.speed" valueReference="9" causality="input" variability="continuous"
      description="Relative wind speed over the deck. Declared range [0, 200] m/s (389 kt), past any hurricane gust; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="m/s" displayUnit="kn" start="0" min="0" max="200"/></ScalarVariable>
    <!-- index 11 --><ScalarVariable name="wind.direction" valueReference="10" causality="input" variability="continuous"
      description="Direction the relative wind comes from, measured from the bow; positive toward port (pi/2 = from the port beam). Declared range +-720 deg: angles wrap, a larger one is a unit mistake; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="rad" displayUnit="deg" start="0" min="-12.566370614359172" max="12.566370614359172"/></ScalarVariable>
    <!-- index 12 --><ScalarVariable name="rotor.thrust" valueReference="11" causality="input" variability="continuous"
      description="Collective thrust along the rotor shaft (body z); positive = lifting; acts with rotor.state = 1 (turning) only. Declared range +-1e6 N, 17.6 times this aircraft's weight (56,937 N); a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="N" displayUnit="lbf" start="0" min="-1000000" max="1000000"/></ScalarVariable>

    <!-- Parameters -->
    <!-- index 13 --><ScalarVariable name="deck.friction" valueReference="12" causality="parameter" variability="tunable" initial="exact"
      description="Tyre-deck friction coefficient mu (0.5: worn deck, the reference analysis's case). Declared range [0, 2]; no tyre on a deck reaches 1.5; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="1" start="0.5" min="0" max="2"/></ScalarVariable>
    <!-- index 14 --><ScalarVariable name="deck.frictionEfficiency" valueReference="13" causality="parameter" variability="tunable" initial="exact"
      description="Friction-utilisation factor eta, declared range (0, 1]: sliding starts at |F_xy| = eta mu N (start 0.6998216: the aircraft data file's value; 1 = plain Coulomb)">
      <Real unit="1" start="0.6998216" min="0" max="1"/></ScalarVariable>
    <!-- index 15 --><ScalarVariable name="aircraft.heading" valueReference="14" causality="parameter" variability="tunable" initial="exact"
      description="Helicopter longitudinal axis from the ship's; positive = nose to port. Declared range +-720 deg: angles wrap, a larger one is a unit mistake; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="rad" displayUnit="deg" start="0" min="-12.566370614359172" max="12.566370614359172"/></ScalarVariable>
    <!-- index 16 --><ScalarVariable name="aircraft.mass" valueReference="15" causality="parameter" variability="fixed" initial="exact"
      description="Gross mass, > 0; overrides the aircraft data file's (default: the file's weight, 12,800 lbf / g = 5805.98 kg). Must lie below the gear static stability limit, the weight at which W h reaches the gear roll or pitch stiffness (this aircraft's data: 35,365 kg, 77,966 lbf): refused at the set with fmi2Error naming the limit; from 25 % of it the FMU logs a warning (the small-rotation model loses accuracy)">
      <Real unit="kg" start="5805.982675021542" min="0"/></ScalarVariable>
    <!-- index 17 --><ScalarVariable name="rotor.state" valueReference="16" causality="parameter" variability="tunable" initial="exact"
      description="Rotor state: 1 turning, 2 stopped (blades extended), 3 folded">
      <Integer start="1" min="1" max="3"/></ScalarVariable>
    <!-- index 18 --><ScalarVariable name="rotor.bladeAzimuth" valueReference="17" causality="parameter" variability="tunable" initial="exact"
      description="Azimuth of stopped blade no. 1 from the helicopter's nose; positive toward port (rotor.state = 2 only). Declared range +-720 deg: angles wrap, a larger one is a unit mistake; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="rad" displayUnit="deg" start="0" min="-12.566370614359172" max="12.566370614359172"/></ScalarVariable>
    <!-- index 19 --><ScalarVariable name="tailWheel.locked" valueReference="18" causality="parameter" variability="tunable" initial="exact"
      description="true: tail wheel locked fore-aft (carries side force, the reference case); false: castoring (carries no side force)">
      <Boolean start="true"/></ScalarVariable>
    <!-- index 20 --><ScalarVariable name="spot.x" valueReference="19" causality="parameter" variability="fixed" initial="exact"
      description="Landing spot relative to the motion-measurement point along deck x; positive = forward. Declared range +-500 m, longer than any ship; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="m" start="0" min="-500" max="500"/></ScalarVariable>
    <!-- index 21 --><ScalarVariable name="spot.y" valueReference="20" causality="parameter" variability="fixed" initial="exact"
      description="Landing spot relative to the motion-measurement point along deck y; positive = to port. Declared range +-500 m, longer than any ship; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="m" start="0" min="-500" max="500"/></ScalarVariable>
    <!-- index 22 --><ScalarVariable name="spot.z" valueReference="21" causality="parameter" variability="fixed" initial="exact"
      description="Landing spot (deck surface) relative to the motion-measurement point along deck z; positive = up. Declared range +-500 m, longer than any ship; a value outside is refused at fmi2Set* like NaN (fmi2Error naming variable, value and bound)">
      <Real unit="m" start="0" min="-500" max="500"/></ScalarVariable>
    <!-- index 23 --><ScalarVariable name="ship.differentiateAngles" valueReference="22" causality="parameter" variability="fixed" initial="exact"
      description="true: derive rates and accelerations from ship.roll and ship.pitch by backward differences over the previous communication step (rates 0 on the first step, accelerations 0 on the first two) instead of reading the rate and acceleration inputs">
      <Boolean start="false"/></ScalarVariable>
    <!-- index 24 --><ScalarVariable name="output.limits" valueReference="23" causality="parameter" variability="tunable" initial="exact"
      description="true: compute limit.slideRoll and limit.liftoffRoll every step (a model-guided, certified root search, the main cost of a step when on)">
      <Boolean start="true"/></ScalarVariable>
    <!-- index 25 --><ScalarVariable name="securing.lashed" valueReference="48" causality="parameter" variability="tunable" initial="exact"
      description="true: the aircraft file's lashings are in force (tension-only ties from aircraft points to deck points, MODEL.md section 10); a file without lashings accepts it and it then changes nothing">
      <Boolean start="false"/></ScalarVariable>
    <!-- index 26 --><ScalarVariable name="model.mode" valueReference="50" causality="parameter" variability="fixed" initial="exact"
      description="1 quasi-steady (MODEL.md sections 4-5: the equilibrium for the inputs of each step); 2 dynamic (MODEL.md section 9: the helicopter's motion over the deck through time, tyres sticking and slipping, wheels lifting, tip-over, touchdown)">
      <Integer start="1" min="1" max="2"/></ScalarVariable>
    <!-- index 27 --><ScalarVariable name="dynamic.stepSize" valueReference="51" causality="parameter" variability="fixed" initial="exact"
      description="Dynamic mode: longest internal integration step; each communication step is cut into equal steps no longer than this. Declared range 1e-6 to 0.01 s; also refused when too long for the gear's stiffest mode (dt w > 1)">
      <Real unit="s" start="0.002" min="0.000001" max="0.01"/></ScalarVariable>
    <!-- index 28 --><ScalarVariable name="landing.sinkRate" valueReference="52" causality="parameter" variability="fixed" initial="exact"
      description="Dynamic mode: > 0 starts a touchdown (wheels just touching the deck, springs unloaded, level with the deck, the c.g. closing on the deck at this speed); 0 starts at rest in the quasi-steady equilibrium of the initial inputs. Declared range 0 to 10 m/s">
      <Real unit="m/s" start="0" min="0" max="10"/></ScalarVariable>
    <!-- index 29 --><ScalarVariable name="slide.criterion" valueReference="57" causality="parameter" variability="tunable" initial="exact"
      description="1 lumped: slide when the total in-plane load reaches eta mu N (MODEL.md section 5; the reference analysis's criterion, on which the SH-2F's eta was fitted); 2 tyres: slide when no set of tyre forces within each tyre's own capacity and law (braked any direction, locked sideways only, castoring none) holds the in-plane load and yaw moment (MODEL.md section 10). Start: the aircraft data file's [friction] slide_criterion (schema 1 lumped, schema 2 tyres)">
      <Integer start="1" min="1" max="2"/></ScalarVariable>

    <!-- Outputs: the quasi-steady equilibrium for the inputs held over the last step -->
    <!-- index 30 --><ScalarVariable name="gear.right.normalForce" valueReference="24" causality="output" variability="continuous" initial="calculated"
      description="Deck force on the helicopter at the right main wheel, normal to the deck (H z); positive = pushing up; >= 0">
      <Real unit="N" displayUnit="lbf" min="0"/></ScalarVariable>
    <!-- index 31 --><ScalarVariable name="gear.left.normalForce" valueReference="25" causality="output" variability="continuous" initial="calculated"
      description="Deck force on the helicopter at the left main wheel, normal to the deck (H z); positive = pushing up; >= 0">
      <Real unit="N" displayUnit="lbf" min="0"/></ScalarVariable>
    <!-- index 32 --><ScalarVariable name="gear.tail.normalForce" valueReference="26" causality="output" variability="continuous" initial="calculated"
      description="Deck force on the helicopter at the tail wheel, normal to the deck (H z); positive = pushing up; >= 0">
      <Real unit="N" displayUnit="lbf" min="0"/></ScalarVariable>
    <!-- index 33 --><ScalarVariable name="gear.right.sideForce" valueReference="27" causality="output" variability="continuous" initial="calculated"
      description="Tyre force on the helicopter at the right main wheel along the helicopter's y axis; positive = to port">
      <Real unit="N" displayUnit="lbf"/></ScalarVariable>
    <!-- index 34 --><ScalarVariable name="gear.left.sideForce" valueReference="28" causality="output" variability="continuous" initial="calculated"
      description="Tyre force on the helicopter at the left main wheel along the helicopter's y axis; positive = to port">
      <Real unit="N" displayUnit="lbf"/></ScalarVariable>
    <!-- index 35 --><ScalarVariable name="gear.tail.sideForce" valueReference="29" causality="output" variability="continuous" initial="calculated"
      description="Tyre force on the helicopter at the tail wheel along the helicopter's y axis; positive = to port (0 when castoring)">
      <Real unit="N" displayUnit="lbf"/></ScalarVariable>
    <!-- index 36 --><ScalarVariable name="gear.right.dragForce" valueReference="30" causality="output" variability="continuous" initial="calculated"
      description="Tyre force on the helicopter at the right main wheel along the helicopter's x axis; positive = forward">
      <Real unit="N" displayUnit="lbf"/></ScalarVariable>
    <!-- index 37 --><ScalarVariable name="gear.left.dragForce" valueReference="31" causality="output" variability="continuous" initial="calculated"
      description="Tyre force on the helicopter at the left main wheel along the helicopter's x axis; positive = forward">
      <Real unit="N" displayUnit="lbf"/></ScalarVariable>
    <!-- index 38 --><ScalarVariable name="gear.tail.dragForce" valueReference="32" causality="output" variability="continuous" initial="calculated"
      description="Tyre force on the helicopter at the tail wheel along the helicopter's x axis; positive = forward (0: the tail wheel rolls fore-aft)">
      <Real unit="N" displayUnit="lbf"/></ScalarVariable>
    <!-- index 39 --><ScalarVariable name="helo.roll" valueReference="33" causality="output" variability="continuous" initial="calculated"
      description="Helicopter roll on its gear relative to the deck (r_x, H axes); positive = right side down; once tipping, the value at lift-off onset">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 40 --><ScalarVariable name="helo.pitch" valueReference="34" causality="output" variability="continuous" initial="calculated"
      description="Helicopter pitch on its gear relative to the deck (r_y, H axes); positive = nose down; once tipping, the value at lift-off onset">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 41 --><ScalarVariable name="helo.yaw" valueReference="35" causality="output" variability="continuous" initial="calculated"
      description="Helicopter yaw on its gear relative to the deck (r_z, H axes); positive = nose to port; once tipping, the value at lift-off onset">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 42 --><ScalarVariable name="helo.x" valueReference="36" causality="output" variability="continuous" initial="calculated"
      description="C.g. displacement from its level-deck position along the helicopter's x axis (H); positive = forward; once tipping, the value at lift-off onset">
      <Real unit="m"/></ScalarVariable>
    <!-- index 43 --><ScalarVariable name="helo.y" valueReference="37" causality="output" variability="continuous" initial="calculated"
      description="C.g. displacement from its level-deck position along the helicopter's y axis (H); positive = to port; once tipping, the value at lift-off onset">
      <Real unit="m"/></ScalarVariable>
    <!-- index 44 --><ScalarVariable name="helo.z" valueReference="38" causality="output" variability="continuous" initial="calculated"
      description="C.g. displacement from its level-deck position normal to the deck (H z); positive = up; once tipping, the value at lift-off onset">
      <Real unit="m"/></ScalarVariable>
    <!-- index 45 --><ScalarVariable name="slide.active" valueReference="39" causality="output" variability="discrete" initial="calculated"
      description="Gross sliding. Quasi-steady mode: the slide criterion met (exactly slide.margin &lt;= 0). Dynamic mode: the helicopter moving over the deck as a whole: every tyre on the deck able to hold in the direction its contact point moves (braked: any; locked: unless rolling along its axis faster than 0.01 m/s and faster than sideways; castoring: never) slipping, or with none able, the c.g. moving over the deck faster than 0.01 m/s (MODEL.md section 9)">
      <Boolean/></ScalarVariable>
    <!-- index 46 --><ScalarVariable name="slide.margin" valueReference="40" causality="output" variability="continuous" initial="calculated"
      description="Slide margin, clamped to [-1000, 1]: lumped 1 - |F_xy| / (eta mu N); per tyre 1 - 1/s, s the largest factor by which the tyres' in-plane load and yaw moment can grow and still be held (MODEL.md section 10); 1 on a level still deck in calm air, 0 at the slide limit, negative beyond">
      <Real unit="1" min="-1000" max="1"/></ScalarVariable>
    <!-- index 47 --><ScalarVariable name="liftoff.active" valueReference="41" causality="output" variability="discrete" initial="calculated"
      description="A wheel has lost contact (tip-off onset; exactly liftoff.margin &lt;= 0)">
      <Boolean/></ScalarVariable>
    <!-- index 48 --><ScalarVariable name="liftoff.wheel" valueReference="42" causality="output" variability="discrete" initial="calculated"
      description="The lifted wheel, by gear in file order: 0 none, 1 right, 2 left, 3 tail">
      <Integer min="0" max="3"/></ScalarVariable>
    <!-- index 49 --><ScalarVariable name="liftoff.margin" valueReference="43" causality="output" variability="continuous" initial="calculated"
      description="Lift-off margin: smallest contact-point load over its level-deck load in the solution with all 3 contact points (right, left, tail) held on the deck, clamped to [-1000, 1]: 1 on a level still deck, 0 at lift-off, negative beyond">
      <Real unit="1" min="-1000" max="1"/></ScalarVariable>
    <!-- index 50 --><ScalarVariable name="limit.slideRoll" valueReference="44" causality="output" variability="continuous" initial="calculated"
      description="Signed ship roll of smallest magnitude within 60 deg at which sliding would start now, every other input held; positive = starboard side down; +-60 deg (sign of the worse side) when none; 0 when limit.valid is false">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 51 --><ScalarVariable name="limit.liftoffRoll" valueReference="45" causality="output" variability="continuous" initial="calculated"
      description="Signed ship roll of smallest magnitude within 60 deg at which a wheel would lift off now, every other input held; positive = starboard side down; +-60 deg (sign of the worse side) when none; 0 when limit.valid is false">
      <Real unit="rad" displayUnit="deg"/></ScalarVariable>
    <!-- index 52 --><ScalarVariable name="limit.valid" valueReference="46" causality="output" variability="discrete" initial="calculated"
      description="true when limit.slideRoll and limit.liftoffRoll were computed for the last step (output.limits true); false: they read 0 and mean nothing">
      <Boolean/></ScalarVariable>
    <!-- index 53 --><ScalarVariable name="status" valueReference="47" causality="output" variability="discrete" initial="calculated"
      description="0 secure, 1 sliding, 2 tipping (a wheel off), 3 airborne, 4 tipped over (dynamic mode: the c.g. has passed over the line of the wheels still on the deck; latched), 5 off the deck (dynamic mode: a wheel's contact point at or past a deck edge, deck.edgeMargin &lt;= 0; latched); the highest that applies">
      <Integer min="0" max="5"/></ScalarVariable>
    <!-- index 54 --><ScalarVariable name="gear.right.slipping" valueReference="103" causality="output" variability="discrete" initial="calculated"
      description="The tyre at the right main wheel slips over the deck (quasi-steady mode: equal to slide.active, the slide criterion being lumped over the gear)">
      <Boolean/></ScalarVariable>
    <!-- index 55 --><ScalarVariable name="gear.left.slipping" valueReference="113" causality="output" variability="discrete" initial="calculated"
      description="The tyre at the left main wheel slips over the deck (quasi-steady mode: equal to slide.active, the slide criterion being lumped over the gear)">
      <Boolean/></ScalarVariable>
    <!-- index 56 --><ScalarVariable name="gear.tail.slipping" valueReference="123" causality="output" variability="discrete" initial="calculated"
      description="The tyre at the tail wheel slips over the deck (quasi-steady mode: equal to slide.active, the slide criterion being lumped over the gear)">
      <Boolean/></ScalarVariable>
    <!-- index 57 --><ScalarVariable name="lashing.fwd_port.tension" valueReference="200" causality="output" variability="continuous" initial="calculated"
      description="Tension in lashing fwd_port (no. 1 of the aircraft file), pulling the helicopter toward its deck point; >= 0: 0 when slack or when securing.lashed is false (pretension 1000 N, breaking load 44482.22 N)">
      <Real unit="N" displayUnit="lbf" min="0"/></ScalarVariable>
    <!-- index 58 --><ScalarVariable name="lashing.fwd_stbd.tension" valueReference="201" causality="output" variability="continuous" initial="calculated"
      description="Tension in lashing fwd_stbd (no. 2 of the aircraft file), pulling the helicopter toward its deck point; >= 0: 0 when slack or when securing.lashed is false (pretension 1000 N, breaking load 44482.22 N)">
      <Real unit="N" displayUnit="lbf" min="0"/></ScalarVariable>
    <!-- index 59 --><ScalarVariable name="lashing.aft_port.tension" valueReference="202" causality="output" variability="continuous" initial="calculated"
      description="Tension in lashing aft_port (no. 3 of the aircraft file), pulling the helicopter toward its deck point; >= 0: 0 when slack or when securing.lashed is false (pretension 1000 N, breaking load 44482.22 N)">
      <Real unit="N" displayUnit="lbf" min="0"/></ScalarVariable>
    <!-- index 60 --><ScalarVariable name="lashing.aft_stbd.tension" valueReference="203" causality="output" variability="continuous" initial="calculated"
      description="Tension in lashing aft_stbd (no. 4 of the aircraft file), pulling the helicopter toward its deck point; >= 0: 0 when slack or when securing.lashed is false (pretension 1000 N, breaking load 44482.22 N)">
      <Real unit="N" displayUnit="lbf" min="0"/></ScalarVariable>
    <!-- index 61 --><ScalarVariable name="securing.margin" valueReference="49" causality="output" variability="continuous" initial="calculated"
      description="Securing margin 1 - max_j T_j / tb_j over the aircraft file's lashings (tension over breaking load), clamped to [-1000, 1]: 0 when a lashing reaches its breaking load, negative beyond; 1 when securing.lashed is false or the file lists no lashings">
      <Real unit="1" min="-1000" max="1"/></ScalarVariable>
    <!-- index 62 --><ScalarVariable name="helo.vx" valueReference="53" causality="output" variability="continuous" initial="calculated"
      description="Dynamic mode: c.g. velocity over the deck along H x (forward); 0 in quasi-steady mode">
      <Real unit="m/s"/></ScalarVariable>
    <!-- index 63 --><ScalarVariable name="helo.vy" valueReference="54" causality="output" variability="continuous" initial="calculated"
      description="Dynamic mode: c.g. velocity over the deck along H y (to port); 0 in quasi-steady mode">
      <Real unit="m/s"/></ScalarVariable>
    <!-- index 64 --><ScalarVariable name="helo.vz" valueReference="55" causality="output" variability="continuous" initial="calculated"
      description="Dynamic mode: c.g. velocity normal to the deck (H z, up); 0 in quasi-steady mode">
      <Real unit="m/s"/></ScalarVariable>
    <!-- index 65 --><ScalarVariable name="slide.distance" valueReference="56" causality="output" variability="continuous" initial="calculated"
      description="Dynamic mode: how far the helicopter has slid over the deck from where it started (straight line), measured by its tyre patches: grows only in an internal step in which a tyre slips, by the mean move of the holding tyres' patches (a locked tyre's patch goes with its wheel fore-aft); with no holding tyre on the deck, by the c.g.'s move while faster than 0.01 m/s. The elastic rocking of the c.g. on the gear does not count; 0 in quasi-steady mode">
      <Real unit="m" min="0"/></ScalarVariable>

    <!-- Parameters -->
    <!-- index 66 --><ScalarVariable name="deck.edgeForward" valueReference="58" causality="parameter" variability="fixed" initial="exact"
      description="Distance in the deck plane from the landing spot (the deck point below the c.g. in its level static state) to the flight deck's forward edge (the hangar face), along deck x; forward. Start 10 m: a frigate's flight deck, about 20-25 m long and 13-15 m wide (estimate). Declared range 0.01 to 500 m; a non-positive distance is refused at fmi2Set* (fmi2Error naming variable and value)">
      <Real unit="m" start="10" min="0.01" max="500"/></ScalarVariable>
    <!-- index 67 --><ScalarVariable name="deck.edgeAft" valueReference="59" causality="parameter" variability="fixed" initial="exact"
      description="Distance in the deck plane from the landing spot (the deck point below the c.g. in its level static state) to the flight deck's aft edge, along deck x; aft. Start 12 m: a frigate's flight deck, about 20-25 m long and 13-15 m wide (estimate). Declared range 0.01 to 500 m; a non-positive distance is refused at fmi2Set* (fmi2Error naming variable and value)">
      <Real unit="m" start="12" min="0.01" max="500"/></ScalarVariable>
    <!-- index 68 --><ScalarVariable name="deck.edgePort" valueReference="60" causality="parameter" variability="fixed" initial="exact"
      description="Distance in the deck plane from the landing spot (the deck point below the c.g. in its level static state) to the flight deck's port edge, along deck y; to port. Start 7 m: a frigate's flight deck, about 20-25 m long and 13-15 m wide (estimate). Declared range 0.01 to 500 m; a non-positive distance is refused at fmi2Set* (fmi2Error naming variable and value)">
      <Real unit="m" start="7" min="0.01" max="500"/></ScalarVariable>
    <!-- index 69 --><ScalarVariable name="deck.edgeStarboard" valueReference="61" causality="parameter" variability="fixed" initial="exact"
      description="Distance in the deck plane from the landing spot (the deck point below the c.g. in its level static state) to the flight deck's starboard edge, along deck y; to starboard. Start 7 m: a frigate's flight deck, about 20-25 m long and 13-15 m wide (estimate). Declared range 0.01 to 500 m; a non-positive distance is refused at fmi2Set* (fmi2Error naming variable and value)">
      <Real unit="m" start="7" min="0.01" max="500"/></ScalarVariable>

    <!-- Outputs: the quasi-steady equilibrium for the inputs held over the last step -->
    <!-- index 70 --><ScalarVariable name="deck.edgeMargin" valueReference="62" causality="output" variability="continuous" initial="calculated"
      description="Least distance in the deck plane from any wheel's contact point to the nearest deck edge (deck.edge*), the helicopter's heading turning its wheel positions into deck axes; negative once past an edge. Quasi-steady mode: the static contact points moved by the solved displacement and rotation; dynamic mode: the moving contact points, and a wheel at or past an edge is status 5 (off the deck, latched)">
      <Real unit="m"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="70"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="70"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
