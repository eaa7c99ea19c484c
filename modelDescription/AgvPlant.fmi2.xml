<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AgvPlant" guid="{9850b58a-dc63-c8b2-85dd-d02310fb9885}" description="Differential-drive AGV on rapier2d: tire slip, castor, DC motors, gearboxes, speed loops, encoders" generationTool="agv cargo xtask fmu" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AgvPlant" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" canBeInstantiatedOnlyOncePerProcess="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="H">
      <BaseUnit kg="1" m="2" s="-2" A="-2"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
    <Unit name="V/(rad/s)">
      <BaseUnit kg="1" m="2" s="-2" A="-1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, steps and other events (with debug logging on)"/>
    <Category name="logStatusWarning" description="Calls answered with a warning"/>
    <Category name="logStatusDiscard" description="Steps discarded"/>
    <Category name="logStatusError" description="Calls refused or failed, with the reason"/>
    <Category name="logStatusFatal" description="Unrecoverable errors"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="physicsStep" valueReference="0" causality="parameter" variability="fixed" description="Physics step; halving it changes a 10 s turn by &lt; 0.05 mm">
      <Real start="0.001" unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="wheelRadiusRight" valueReference="1" causality="parameter" variability="fixed" description="True right wheel radius (differ from the controller&apos;s for a calibration error)">
      <Real start="0.051" unit="m"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="wheelRadiusLeft" valueReference="2" causality="parameter" variability="fixed" description="True left wheel radius">
      <Real start="0.051" unit="m"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="halfTrack" valueReference="3" causality="parameter" variability="fixed" description="True half track b">
      <Real start="0.12" unit="m"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="gearRatio" valueReference="4" causality="parameter" variability="fixed" description="Gear ratio N (motor turns per wheel turn); the encoder gives encoderCountsPerRev / gearRatio counts a motor turn">
      <Real start="50.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="gearEfficiency" valueReference="5" causality="parameter" variability="fixed" description="Gearbox efficiency, motor driving (back-driven the loss is N / efficiency)">
      <Real start="0.84"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="frictionCoefficient" valueReference="6" causality="parameter" variability="fixed" description="Tire adhesion (peak) friction coefficient on the floor">
      <Real start="0.8"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="slidingFrictionCoefficient" valueReference="7" causality="parameter" variability="fixed" description="Tire sliding friction coefficient">
      <Real start="0.6"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="loadSensitivity" valueReference="8" causality="parameter" variability="fixed" description="Friction load sensitivity c: mu = mu0 (1 - c (Fz / Fz0 - 1))">
      <Real start="0.15"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="chassisMass" valueReference="9" causality="parameter" variability="fixed" description="Chassis mass without payload">
      <Real start="20.0" unit="kg"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="chassisInertia" valueReference="10" causality="parameter" variability="fixed" description="Chassis yaw inertia about its centre of mass">
      <Real start="0.4166666666666667" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="comX" valueReference="11" causality="parameter" variability="fixed" description="Chassis centre of mass ahead of the axle">
      <Real start="0.08" unit="m"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="comY" valueReference="12" causality="parameter" variability="fixed" description="Chassis centre of mass left of the axle centre">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="payloadMass" valueReference="13" causality="parameter" variability="fixed" description="Payload mass">
      <Real start="0.0" unit="kg"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="payloadX" valueReference="14" causality="parameter" variability="fixed" description="Payload centre of mass ahead of the axle">
      <Real start="0.08" unit="m"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="payloadY" valueReference="15" causality="parameter" variability="fixed" description="Payload centre of mass left of the axle centre">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="motorResistance" valueReference="16" causality="parameter" variability="fixed" description="Armature resistance R">
      <Real start="2.18" unit="Ohm"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="motorInductance" valueReference="17" causality="parameter" variability="fixed" description="Armature inductance L">
      <Real start="0.001" unit="H"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="torqueConstant" valueReference="18" causality="parameter" variability="fixed" description="Motor torque constant Kt = back-EMF constant Ke">
      <Real start="0.011" unit="N.m/A"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="rotorInertia" valueReference="19" causality="parameter" variability="fixed" description="Motor rotor inertia">
      <Real start="2.5e-6" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="motorCoulombFriction" valueReference="20" causality="parameter" variability="fixed" description="Motor shaft Coulomb friction">
      <Real start="0.0005" unit="N.m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="speedLoopPeriod" valueReference="21" causality="parameter" variability="fixed" description="Period of the wheel-speed PI loops">
      <Real start="0.001" unit="s"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="speedLoopKp" valueReference="22" causality="parameter" variability="fixed" description="Wheel-speed PI proportional gain">
      <Real start="20.0" unit="V/(rad/s)"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="speedLoopTi" valueReference="23" causality="parameter" variability="fixed" description="Wheel-speed PI integral time">
      <Real start="0.286" unit="s"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="supplyVoltage" valueReference="24" causality="parameter" variability="fixed" description="Motor supply voltage: the PI output limit">
      <Real start="12.0" unit="V"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="castorX" valueReference="25" causality="parameter" variability="fixed" description="Castor swivel axis ahead of the axle">
      <Real start="0.25" unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="castorTrail" valueReference="26" causality="parameter" variability="fixed" description="Castor trail">
      <Real start="0.03" unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="castorSwivelFriction" valueReference="27" causality="parameter" variability="fixed" description="Castor swivel Coulomb friction">
      <Real start="0.03" unit="N.m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="castorInitialAngle" valueReference="28" causality="parameter" variability="fixed" description="Castor swivel angle at t = 0 (0 trailing, pi reversed)">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="initialX" valueReference="29" causality="parameter" variability="fixed" description="Pose of C at t = 0, x">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="initialY" valueReference="30" causality="parameter" variability="fixed" description="Pose of C at t = 0, y">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="initialTheta" valueReference="31" causality="parameter" variability="fixed" description="Pose of C at t = 0, heading">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="zoneX" valueReference="32" causality="parameter" variability="fixed" description="Centre x of a circular zone of other friction (a wet patch)">
      <Real start="0.7" unit="m"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="zoneY" valueReference="33" causality="parameter" variability="fixed" description="Centre y of the zone">
      <Real start="0.7" unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="zoneRadius" valueReference="34" causality="parameter" variability="fixed" description="Radius of the zone; 0: no zone">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="zoneFrictionCoefficient" valueReference="35" causality="parameter" variability="fixed" description="Adhesion coefficient inside the zone">
      <Real start="0.2"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="zoneSlidingFrictionCoefficient" valueReference="36" causality="parameter" variability="fixed" description="Sliding coefficient inside the zone">
      <Real start="0.15"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="gearBacklash" valueReference="37" causality="parameter" variability="fixed" description="Gearbox backlash at the wheel, full width (0: rigid)">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="comHeight" valueReference="38" causality="parameter" variability="fixed" description="Height of the centre of mass, for load transfer under acceleration (0: static loads)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="encoderCountsPerRev" valueReference="39" causality="parameter" variability="fixed" description="Encoder counts per wheel revolution (x4 quadrature decoding on the motor shaft: a whole number of counts per motor turn), the controller&apos;s encoderCountsPerRev in the same unit">
      <Integer start="3200"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="wheelSpeedRightCmd" valueReference="40" causality="input" variability="continuous" description="Right wheel-speed setpoint, held (eq. 4 from the controller)">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="wheelSpeedLeftCmd" valueReference="41" causality="input" variability="continuous" description="Left wheel-speed setpoint, held">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="encoderLeft" valueReference="42" causality="output" variability="discrete" initial="calculated" description="Cumulative left encoder count on the motor shaft (wraps around)">
      <Integer/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="encoderRight" valueReference="43" causality="output" variability="discrete" initial="calculated" description="Cumulative right encoder count on the motor shaft (wraps around)">
      <Integer/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="x" valueReference="44" causality="output" variability="continuous" initial="calculated" description="True x of C">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="y" valueReference="45" causality="output" variability="continuous" initial="calculated" description="True y of C">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="theta" valueReference="46" causality="output" variability="continuous" initial="calculated" description="True heading, unwrapped">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="forwardSpeed" valueReference="47" causality="output" variability="continuous" initial="calculated" description="Velocity of C along the heading">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="lateralSpeed" valueReference="48" causality="output" variability="continuous" initial="calculated" description="Velocity of C across the heading (0 without slip, eq. 1)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="turnRate" valueReference="49" causality="output" variability="continuous" initial="calculated" description="Yaw rate">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="wheelSpeedRight" valueReference="50" causality="output" variability="continuous" initial="calculated" description="Right wheel speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="wheelSpeedLeft" valueReference="51" causality="output" variability="continuous" initial="calculated" description="Left wheel speed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="slipRight" valueReference="52" causality="output" variability="continuous" initial="calculated" description="Right longitudinal slip velocity v_x - r w">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="slipLeft" valueReference="53" causality="output" variability="continuous" initial="calculated" description="Left longitudinal slip velocity v_x - r w">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="slipRatioRight" valueReference="54" causality="output" variability="continuous" initial="calculated" description="Right longitudinal slip ratio">
      <Real/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="slipRatioLeft" valueReference="55" causality="output" variability="continuous" initial="calculated" description="Left longitudinal slip ratio">
      <Real/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="slipAngleRight" valueReference="56" causality="output" variability="continuous" initial="calculated" description="Right lateral slip angle">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="slipAngleLeft" valueReference="57" causality="output" variability="continuous" initial="calculated" description="Left lateral slip angle">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="currentRight" valueReference="58" causality="output" variability="continuous" initial="calculated" description="Right motor current">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="currentLeft" valueReference="59" causality="output" variability="continuous" initial="calculated" description="Left motor current">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="voltageRight" valueReference="60" causality="output" variability="continuous" initial="calculated" description="Right motor voltage">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="voltageLeft" valueReference="61" causality="output" variability="continuous" initial="calculated" description="Left motor voltage">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="castorAngle" valueReference="62" causality="output" variability="continuous" initial="calculated" description="Castor swivel angle relative to the chassis (0 trailing)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="gyroNoiseDensity" valueReference="63" causality="parameter" variability="fixed" description="Gyro white rate-noise density, the angle random walk (deg/s/sqrt(Hz))">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="gyroTurnOnBias" valueReference="64" causality="parameter" variability="fixed" description="Gyro bias at power-up (deg/s)">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="gyroBiasInstability" valueReference="65" causality="parameter" variability="fixed" description="Gyro in-run bias stability, the Allan curve&apos;s floor (deg/s): the wandering bias is first-order Gauss-Markov of standard deviation this / 0.6174">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="gyroBiasCorrelationTime" valueReference="66" causality="parameter" variability="fixed" description="Correlation time of the gyro&apos;s wandering bias">
      <Real start="100.0" unit="s"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="gyroScaleError" valueReference="67" causality="parameter" variability="fixed" description="Gyro scale-factor error (fraction)">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="gyroRange" valueReference="68" causality="parameter" variability="fixed" description="Gyro full-scale range (deg/s): rates beyond it saturate">
      <Real start="2000.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="gyroLsbPerDps" valueReference="69" causality="parameter" variability="fixed" description="Gyro output scale (LSB per deg/s): the controller&apos;s gyroLsbPerDps">
      <Real start="1000.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="gyroOutputRate" valueReference="70" causality="parameter" variability="fixed" description="Gyro output data rate: the controller&apos;s gyroOutputRate">
      <Real start="1000.0" unit="Hz"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="gyroSeed" valueReference="71" causality="parameter" variability="fixed" description="Seed of the gyro&apos;s noise generator (&gt;= 0)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="gyroCounts" valueReference="72" causality="output" variability="discrete" initial="calculated" description="The gyro&apos;s running sum of output words (LSB, wraps around): turned angle in deg = difference / (gyroLsbPerDps gyroOutputRate)">
      <Integer/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="setpointRamp" valueReference="73" causality="parameter" variability="fixed" description="Drive firmware: the PI setpoint moves toward the commanded wheel speed by at most this rate (0: no ramp)">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="tireModel" valueReference="74" causality="parameter" variability="fixed" description="Tyre force law: 0 regularised slip-velocity law (friction-scaled stiffness), 1 brush tyre with relaxation length (stiffness independent of friction)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="brushLongitudinalStiffness" valueReference="75" causality="parameter" variability="fixed" description="Brush tyre: longitudinal slip stiffness per newton of load (N per unit slip per N)">
      <Real start="3.2"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="brushCorneringStiffness" valueReference="76" causality="parameter" variability="fixed" description="Brush tyre: cornering stiffness per newton of load (N per rad per N)">
      <Real start="3.2" unit="1/rad"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="brushRelaxationLength" valueReference="77" causality="parameter" variability="fixed" description="Brush tyre: relaxation length of the slip">
      <Real start="0.0019" unit="m"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="markerGridSpacing" valueReference="78" causality="parameter" variability="fixed" description="Floor markers: a rectangular grid of codes heading along +x, this far apart (0: no markers); ids count row by row from 1 (column c, row r from 0: 1 + r markerGridColumns + c)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="markerGridColumns" valueReference="79" causality="parameter" variability="fixed" description="Floor markers along x">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="markerGridRows" valueReference="80" causality="parameter" variability="fixed" description="Floor markers along y">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="markerGridX" valueReference="81" causality="parameter" variability="fixed" description="x of the grid&apos;s first marker (id 1)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="markerGridY" valueReference="82" causality="parameter" variability="fixed" description="y of the grid&apos;s first marker (id 1)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="beaconCount" valueReference="83" causality="parameter" variability="fixed" description="Ultrasonic beacons: slots 1 to this (at most 8) hold one, in the order of the receiver&apos;s ranges">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="beacon1X" valueReference="84" causality="parameter" variability="fixed" description="x of beacon 1 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="beacon1Y" valueReference="85" causality="parameter" variability="fixed" description="y of beacon 1 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="beacon1Height" valueReference="86" causality="parameter" variability="fixed" description="Height of beacon 1 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="beacon2X" valueReference="87" causality="parameter" variability="fixed" description="x of beacon 2 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="beacon2Y" valueReference="88" causality="parameter" variability="fixed" description="y of beacon 2 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="beacon2Height" valueReference="89" causality="parameter" variability="fixed" description="Height of beacon 2 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="beacon3X" valueReference="90" causality="parameter" variability="fixed" description="x of beacon 3 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="beacon3Y" valueReference="91" causality="parameter" variability="fixed" description="y of beacon 3 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="beacon3Height" valueReference="92" causality="parameter" variability="fixed" description="Height of beacon 3 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="beacon4X" valueReference="93" causality="parameter" variability="fixed" description="x of beacon 4 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="beacon4Y" valueReference="94" causality="parameter" variability="fixed" description="y of beacon 4 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="beacon4Height" valueReference="95" causality="parameter" variability="fixed" description="Height of beacon 4 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="beacon5X" valueReference="96" causality="parameter" variability="fixed" description="x of beacon 5 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="beacon5Y" valueReference="97" causality="parameter" variability="fixed" description="y of beacon 5 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="beacon5Height" valueReference="98" causality="parameter" variability="fixed" description="Height of beacon 5 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="beacon6X" valueReference="99" causality="parameter" variability="fixed" description="x of beacon 6 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="beacon6Y" valueReference="100" causality="parameter" variability="fixed" description="y of beacon 6 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="beacon6Height" valueReference="101" causality="parameter" variability="fixed" description="Height of beacon 6 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="beacon7X" valueReference="102" causality="parameter" variability="fixed" description="x of beacon 7 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="beacon7Y" valueReference="103" causality="parameter" variability="fixed" description="y of beacon 7 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="beacon7Height" valueReference="104" causality="parameter" variability="fixed" description="Height of beacon 7 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="beacon8X" valueReference="105" causality="parameter" variability="fixed" description="x of beacon 8 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="beacon8Y" valueReference="106" causality="parameter" variability="fixed" description="y of beacon 8 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="beacon8Height" valueReference="107" causality="parameter" variability="fixed" description="Height of beacon 8 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="markerSurveyPositionError" valueReference="108" causality="parameter" variability="fixed" description="Floor markers: standard deviation of each position coordinate of a marker&apos;s true place against the grid&apos;s (drawn from markerReaderSeed)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="markerSurveyAngleError" valueReference="109" causality="parameter" variability="fixed" description="Floor markers: standard deviation of a marker&apos;s true heading against the grid&apos;s">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="markerReaderEnabled" valueReference="110" causality="parameter" variability="fixed" description="The robot carries a downward marker reader (camera or transponder antenna) at C">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="markerReaderWindow" valueReference="111" causality="parameter" variability="fixed" description="Marker reader: side of the square window in which a marker&apos;s centre is read">
      <Real start="0.1" unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="markerReaderPositionNoise" valueReference="112" causality="parameter" variability="fixed" description="Marker reader: standard deviation of each position coordinate read">
      <Real start="0.0005" unit="m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="markerReaderAngleNoise" valueReference="113" causality="parameter" variability="fixed" description="Marker reader: standard deviation of the angle read">
      <Real start="0.0017453292519943296" unit="rad"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="markerReaderLatency" valueReference="114" causality="parameter" variability="fixed" description="Marker reader: time from a frame to its reading">
      <Real start="0.02" unit="s"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="markerReaderMissProbability" valueReference="115" causality="parameter" variability="fixed" description="Marker reader: probability that a pass over a marker gives no reading">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="markerReaderFrameRate" valueReference="116" causality="parameter" variability="fixed" description="Marker reader: frames a second">
      <Real start="30.0" unit="Hz"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="markerReaderSeed" valueReference="117" causality="parameter" variability="fixed" description="Marker reader: seed of its noise, its misses and the survey&apos;s error">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="beaconReceiverEnabled" valueReference="118" causality="parameter" variability="fixed" description="The robot carries an ultrasonic receiver ranging the beacons (Kim et al., the paper&apos;s reference [1])">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="beaconReceiverRate" valueReference="119" causality="parameter" variability="fixed" description="Beacon receiver: epochs a second">
      <Real start="10.0" unit="Hz"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="beaconReceiverNoise" valueReference="120" causality="parameter" variability="fixed" description="Beacon receiver: standard deviation of a range">
      <Real start="0.01" unit="m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="beaconReceiverMaxRange" valueReference="121" causality="parameter" variability="fixed" description="Beacon receiver: farthest range measured">
      <Real start="12.0" unit="m"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="beaconReceiverDropoutProbability" valueReference="122" causality="parameter" variability="fixed" description="Beacon receiver: probability that a range is lost">
      <Real start="0.05"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="beaconReceiverOutlierProbability" valueReference="123" causality="parameter" variability="fixed" description="Beacon receiver: probability that a range comes by an echo (multipath)">
      <Real start="0.02"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="beaconReceiverOutlierExtra" valueReference="124" causality="parameter" variability="fixed" description="Beacon receiver: longest extra path of an echo">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="beaconReceiverLatency" valueReference="125" causality="parameter" variability="fixed" description="Beacon receiver: time from an epoch to its ranges">
      <Real start="0.02" unit="s"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="beaconReceiverSeed" valueReference="126" causality="parameter" variability="fixed" description="Beacon receiver: seed of its noise, dropouts and echoes">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="measuringWheelsEnabled" valueReference="127" causality="parameter" variability="fixed" description="The robot carries two spring-loaded, free-rolling measuring wheels with their own encoders">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="measuringWheelRadius" valueReference="128" causality="parameter" variability="fixed" description="Measuring wheels: radius">
      <Real start="0.03" unit="m"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="measuringHalfTrack" valueReference="129" causality="parameter" variability="fixed" description="Measuring wheels: distance of each from C along the axle">
      <Real start="0.17" unit="m"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="measuringCountsPerRev" valueReference="130" causality="parameter" variability="fixed" description="Measuring wheels: encoder counts per wheel revolution (x4 decoding)">
      <Integer start="8192"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="measuringPreload" valueReference="131" causality="parameter" variability="fixed" description="Measuring wheels: the spring&apos;s preload on each">
      <Real start="40.0" unit="N"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="measuringInertia" valueReference="132" causality="parameter" variability="fixed" description="Measuring wheels: each wheel&apos;s spin inertia">
      <Real start="3e-5" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="measuringBearingTorque" valueReference="133" causality="parameter" variability="fixed" description="Measuring wheels: each wheel&apos;s bearing drag torque">
      <Real start="0.002" unit="N.m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="markerCount" valueReference="134" causality="output" variability="discrete" initial="calculated" description="Marker readings so far: each new reading counts one up (0 before the first)">
      <Integer/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="markerId" valueReference="135" causality="output" variability="discrete" initial="calculated" description="The id of the latest marker read">
      <Integer/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="markerX" valueReference="136" causality="output" variability="discrete" initial="calculated" description="The reader&apos;s x in the latest marker&apos;s frame">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="markerY" valueReference="137" causality="output" variability="discrete" initial="calculated" description="The reader&apos;s y in the latest marker&apos;s frame">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="markerTheta" valueReference="138" causality="output" variability="discrete" initial="calculated" description="The reader&apos;s heading in the latest marker&apos;s frame">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="markerCapturedAt" valueReference="139" causality="output" variability="discrete" initial="calculated" description="When the latest marker reading was taken (it arrives markerReaderLatency later)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="beaconEpoch" valueReference="140" causality="output" variability="discrete" initial="calculated" description="Beacon epochs so far: each new epoch counts one up (0 before the first)">
      <Integer/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="beaconCapturedAt" valueReference="141" causality="output" variability="discrete" initial="calculated" description="When the latest epoch&apos;s pulses were sent">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="beaconRange1" valueReference="142" causality="output" variability="discrete" initial="calculated" description="The beacon receiver&apos;s range to beacon 0 + 1 at its latest epoch; 0 where none came (a dropout, out of range, no such beacon)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="beaconRange2" valueReference="143" causality="output" variability="discrete" initial="calculated" description="The beacon receiver&apos;s range to beacon 1 + 1 at its latest epoch; 0 where none came (a dropout, out of range, no such beacon)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="beaconRange3" valueReference="144" causality="output" variability="discrete" initial="calculated" description="The beacon receiver&apos;s range to beacon 2 + 1 at its latest epoch; 0 where none came (a dropout, out of range, no such beacon)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="beaconRange4" valueReference="145" causality="output" variability="discrete" initial="calculated" description="The beacon receiver&apos;s range to beacon 3 + 1 at its latest epoch; 0 where none came (a dropout, out of range, no such beacon)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="beaconRange5" valueReference="146" causality="output" variability="discrete" initial="calculated" description="The beacon receiver&apos;s range to beacon 4 + 1 at its latest epoch; 0 where none came (a dropout, out of range, no such beacon)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="beaconRange6" valueReference="147" causality="output" variability="discrete" initial="calculated" description="The beacon receiver&apos;s range to beacon 5 + 1 at its latest epoch; 0 where none came (a dropout, out of range, no such beacon)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="beaconRange7" valueReference="148" causality="output" variability="discrete" initial="calculated" description="The beacon receiver&apos;s range to beacon 6 + 1 at its latest epoch; 0 where none came (a dropout, out of range, no such beacon)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="beaconRange8" valueReference="149" causality="output" variability="discrete" initial="calculated" description="The beacon receiver&apos;s range to beacon 7 + 1 at its latest epoch; 0 where none came (a dropout, out of range, no such beacon)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="measuringLeft" valueReference="150" causality="output" variability="discrete" initial="calculated" description="Cumulative left measuring-wheel encoder count (wraps around)">
      <Integer/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="measuringRight" valueReference="151" causality="output" variability="discrete" initial="calculated" description="Cumulative right measuring-wheel encoder count (wraps around)">
      <Integer/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="markerValid" valueReference="152" causality="output" variability="discrete" initial="calculated" description="The reader&apos;s code-valid bit: true while the marker of the latest reading is in the window (from the reading&apos;s arrival), false for a missed pass and between markers, where the latest reading is held">
      <Boolean/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="peakSubsteps" valueReference="153" causality="parameter" variability="fixed" description="Sub-steps of a physics step in which a wheel&apos;s or the castor&apos;s grip breaks, is about to or has just come back, under the regularised tyre law (1: none; the brush law is never sub-stepped)">
      <Integer start="4"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="" dependenciesKind=""/>
      <Unknown index="47" dependencies="" dependenciesKind=""/>
      <Unknown index="48" dependencies="" dependenciesKind=""/>
      <Unknown index="49" dependencies="" dependenciesKind=""/>
      <Unknown index="50" dependencies="" dependenciesKind=""/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="" dependenciesKind=""/>
      <Unknown index="54" dependencies="" dependenciesKind=""/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="" dependenciesKind=""/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="" dependenciesKind=""/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="73" dependencies="" dependenciesKind=""/>
      <Unknown index="135" dependencies="" dependenciesKind=""/>
      <Unknown index="136" dependencies="" dependenciesKind=""/>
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
      <Unknown index="148" dependencies="" dependenciesKind=""/>
      <Unknown index="149" dependencies="" dependenciesKind=""/>
      <Unknown index="150" dependencies="" dependenciesKind=""/>
      <Unknown index="151" dependencies="" dependenciesKind=""/>
      <Unknown index="152" dependencies="" dependenciesKind=""/>
      <Unknown index="153" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 64 65 66 67 68 69 70 71 72 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
