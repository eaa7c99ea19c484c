<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="AgvController" instantiationToken="{1fe89644-7309-9ec8-6187-2cbc8eab6a68}" description="Lyapunov trajectory-tracking controller of a differential-drive AGV (eta^3 path, eq. 10, odometry eq. 13)" generationTool="agv cargo xtask fmu" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="AgvController" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="1/m2">
      <BaseUnit m="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="rad2">
      <BaseUnit rad="2"/>
    </Unit>
    <Unit name="rad2/s2">
      <BaseUnit s="-2" rad="2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Float64_m" unit="m"/>
    <Float64Type name="Float64_s" unit="s"/>
    <Float64Type name="Float64_rad" unit="rad"/>
    <Float64Type name="Float64_m_s" unit="m/s"/>
    <Float64Type name="Float64_m_s2" unit="m/s2"/>
    <Float64Type name="Float64_m_s3" unit="m/s3"/>
    <Float64Type name="Float64_rad_s" unit="rad/s"/>
    <Float64Type name="Float64_1_s" unit="1/s"/>
    <Float64Type name="Float64_1_m" unit="1/m"/>
    <Float64Type name="Float64_1_m2" unit="1/m2"/>
    <Float64Type name="Float64_m2" unit="m2"/>
    <Float64Type name="Float64_rad2" unit="rad2"/>
    <Float64Type name="Float64_rad2_s2" unit="rad2/s2"/>
    <Float64Type name="Float64_Hz" unit="Hz"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, steps and other events (with debug logging on)"/>
    <Category name="logStatusWarning" description="Calls answered with a warning"/>
    <Category name="logStatusDiscard" description="Steps discarded"/>
    <Category name="logStatusError" description="Calls refused or failed, with the reason"/>
    <Category name="logStatusFatal" description="Unrecoverable errors"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="49.03693706141398" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1" causality="independent" variability="continuous" description="Simulation time"/>
    <Float64 name="k1" valueReference="2" causality="parameter" variability="fixed" start="9.0" declaredType="Float64_1_s" description="Gain k1 of the control law (eq. 10): tangential error to speed"/>
    <Float64 name="k2" valueReference="3" causality="parameter" variability="fixed" start="4000.0" declaredType="Float64_1_m2" description="Gain k2 of the control law (eq. 10): lateral error times vr to turn rate"/>
    <Float64 name="k3" valueReference="4" causality="parameter" variability="fixed" start="1.0" declaredType="Float64_1_s" description="Gain k3 of the control law (eq. 10): heading error to turn rate"/>
    <Float64 name="wheelRadius" valueReference="5" causality="parameter" variability="fixed" start="0.051" declaredType="Float64_m" description="Nominal wheel radius r (eq. 4, 11, 12)"/>
    <Float64 name="halfTrack" valueReference="6" causality="parameter" variability="fixed" start="0.12" declaredType="Float64_m" description="Nominal half track b: distance of each drive wheel from C (eq. 4, 12)"/>
    <Float64 name="sampleTime" valueReference="7" causality="parameter" variability="fixed" start="0.1" declaredType="Float64_s" description="Sample time Ts of the controller and odometry (eq. 13); samples at startTime + k Ts"/>
    <Float64 name="referenceSpeed" valueReference="8" causality="parameter" variability="fixed" start="0.05" declaredType="Float64_m_s" description="Speed vr of the reference point along the path (eq. 5): constant with speedProfile 0, the cruise speed of the limited profile with 1"/>
    <Float64 name="vMax" valueReference="9" causality="parameter" variability="fixed" start="0.2" declaredType="Float64_m_s" description="Limit on |v|"/>
    <Float64 name="wMax" valueReference="10" causality="parameter" variability="fixed" start="0.785" declaredType="Float64_rad_s" description="Limit on |w|"/>
    <Int32 name="encoderCountsPerRev" valueReference="11" causality="parameter" variability="fixed" start="3200" description="Encoder counts per wheel revolution (eq. 11, 12)"/>
    <Float64 name="startX" valueReference="12" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_m" description="Path start A, x"/>
    <Float64 name="startY" valueReference="13" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_m" description="Path start A, y"/>
    <Float64 name="startTheta" valueReference="14" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_rad" description="Path start A, heading"/>
    <Float64 name="goalX" valueReference="15" causality="parameter" variability="fixed" start="1.4" declaredType="Float64_m" description="Path goal B, x"/>
    <Float64 name="goalY" valueReference="16" causality="parameter" variability="fixed" start="1.4" declaredType="Float64_m" description="Path goal B, y"/>
    <Float64 name="goalTheta" valueReference="17" causality="parameter" variability="fixed" start="0.2617993877991494" declaredType="Float64_rad" description="Path goal B, heading"/>
    <Float64 name="eta1" valueReference="18" causality="parameter" variability="fixed" start="1.979898987322333" declaredType="Float64_m" description="eta^3-spline shape: path speed |p&apos;| at A (&gt; 0; default |AB| of the default poses)"/>
    <Float64 name="eta2" valueReference="19" causality="parameter" variability="fixed" start="1.979898987322333" declaredType="Float64_m" description="eta^3-spline shape: path speed |p&apos;| at B (&gt; 0; default |AB| of the default poses)"/>
    <Float64 name="eta3" valueReference="20" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_m" description="eta^3-spline shape: tangential p&apos;&apos; at A"/>
    <Float64 name="eta4" valueReference="21" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_m" description="eta^3-spline shape: tangential p&apos;&apos; at B"/>
    <Float64 name="eta5" valueReference="22" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_m" description="eta^3-spline shape: tangential p&apos;&apos;&apos; at A"/>
    <Float64 name="eta6" valueReference="23" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_m" description="eta^3-spline shape: tangential p&apos;&apos;&apos; at B"/>
    <Float64 name="startCurvature" valueReference="24" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_1_m" description="Path curvature at A"/>
    <Float64 name="goalCurvature" valueReference="25" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_1_m" description="Path curvature at B"/>
    <Float64 name="startCurvatureRate" valueReference="26" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_1_m2" description="Path curvature derivative dkappa/ds at A"/>
    <Float64 name="goalCurvatureRate" valueReference="27" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_1_m2" description="Path curvature derivative dkappa/ds at B"/>
    <Float64 name="initialX" valueReference="28" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_m" description="Initial pose estimate of the odometry, x (eq. 13)"/>
    <Float64 name="initialY" valueReference="29" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_m" description="Initial pose estimate of the odometry, y (eq. 13)"/>
    <Float64 name="initialTheta" valueReference="30" causality="parameter" variability="fixed" start="0.0" declaredType="Float64_rad" description="Initial pose estimate of the odometry, heading (eq. 13)"/>
    <Int32 name="odometryMethod" valueReference="31" causality="parameter" variability="fixed" start="0" description="Odometry update: 0 Euler (eq. 13), 1 midpoint, 2 exact arc"/>
    <Int32 name="limitMode" valueReference="32" causality="parameter" variability="fixed" start="0" description="Limits: 0 clip v and w each, 1 scale (v, w) together (keeps w/v)"/>
    <Int32 name="encoderLeft" valueReference="33" causality="input" variability="discrete" start="0" description="Cumulative encoder count of the left wheel (wraps around)"/>
    <Int32 name="encoderRight" valueReference="34" causality="input" variability="discrete" start="0" description="Cumulative encoder count of the right wheel (wraps around)"/>
    <Float64 name="wheelSpeedRightCmd" valueReference="35" causality="output" variability="discrete" initial="calculated" declaredType="Float64_rad_s" description="Right wheel speed command, (v + b w) / r (eq. 4)"/>
    <Float64 name="wheelSpeedLeftCmd" valueReference="36" causality="output" variability="discrete" initial="calculated" declaredType="Float64_rad_s" description="Left wheel speed command, (v - b w) / r (eq. 4)"/>
    <Float64 name="vCmd" valueReference="37" causality="output" variability="discrete" initial="calculated" declaredType="Float64_m_s" description="Speed command v after the limits (eq. 10)"/>
    <Float64 name="wCmd" valueReference="38" causality="output" variability="discrete" initial="calculated" declaredType="Float64_rad_s" description="Turn-rate command w after the limits (eq. 10)"/>
    <Float64 name="xEst" valueReference="39" causality="output" variability="discrete" initial="calculated" declaredType="Float64_m" description="Odometry estimate x (eq. 13)"/>
    <Float64 name="yEst" valueReference="40" causality="output" variability="discrete" initial="calculated" declaredType="Float64_m" description="Odometry estimate y (eq. 13)"/>
    <Float64 name="thetaEst" valueReference="41" causality="output" variability="discrete" initial="calculated" declaredType="Float64_rad" description="Odometry estimate of the heading, unwrapped (eq. 13)"/>
    <Float64 name="refX" valueReference="42" causality="output" variability="discrete" initial="calculated" declaredType="Float64_m" description="Reference point R, x (eq. 5)"/>
    <Float64 name="refY" valueReference="43" causality="output" variability="discrete" initial="calculated" declaredType="Float64_m" description="Reference point R, y (eq. 5)"/>
    <Float64 name="refTheta" valueReference="44" causality="output" variability="discrete" initial="calculated" declaredType="Float64_rad" description="Reference heading theta_r: the path tangent (eq. 5)"/>
    <Float64 name="refV" valueReference="45" causality="output" variability="discrete" initial="calculated" declaredType="Float64_m_s" description="Reference speed vr; 0 once the goal is reached (eq. 5)"/>
    <Float64 name="refW" valueReference="46" causality="output" variability="discrete" initial="calculated" declaredType="Float64_rad_s" description="Reference turn rate wr = curvature * vr (eq. 5)"/>
    <Float64 name="e1" valueReference="47" causality="output" variability="discrete" initial="calculated" declaredType="Float64_m" description="Tangential tracking error (eq. 6)"/>
    <Float64 name="e2" valueReference="48" causality="output" variability="discrete" initial="calculated" declaredType="Float64_m" description="Lateral tracking error (eq. 6)"/>
    <Float64 name="e3" valueReference="49" causality="output" variability="discrete" initial="calculated" declaredType="Float64_rad" description="Heading tracking error, wrapped to (-pi, pi] (eq. 6)"/>
    <Float64 name="lyapunov" valueReference="50" causality="output" variability="discrete" initial="calculated" declaredType="Float64_m2" description="Lyapunov function V (eq. 8)"/>
    <Boolean name="limitActive" valueReference="51" causality="output" variability="discrete" initial="calculated" description="True when |v| &gt; vMax or |w| &gt; wMax before the limits"/>
    <Boolean name="finished" valueReference="52" causality="output" variability="discrete" initial="calculated" description="True once the reference has reached the goal"/>
    <Int32 name="commandDelaySamples" valueReference="53" causality="parameter" variability="fixed" start="0" description="Samples before a command acts: 0 the paper&apos;s timing; 1 it acts from the next sample (a Jacobi master, a bus), and the controller aims it at its pose predicted one sample ahead: outputs then no longer change with the counts set at that point"/>
    <Int32 name="gyroCounts" valueReference="54" causality="input" variability="discrete" start="0" description="The gyro&apos;s running sum of output words (LSB, wraps around): AgvPlant&apos;s gyroCounts"/>
    <Int32 name="estimator" valueReference="55" causality="parameter" variability="fixed" start="0" description="Pose estimator: 0 encoders (eq. 11-13), 1 gyrodometry (Borenstein and Feng 1996), 2 EKF over (x, y, theta, gyro bias)"/>
    <Float64 name="gyroLsbPerDps" valueReference="56" causality="parameter" variability="fixed" start="1000.0" description="The gyro&apos;s output scale (LSB per deg/s), as AgvPlant&apos;s gyroLsbPerDps"/>
    <Float64 name="gyroOutputRate" valueReference="57" causality="parameter" variability="fixed" start="1000.0" declaredType="Float64_Hz" description="The gyro&apos;s output data rate, as AgvPlant&apos;s gyroOutputRate"/>
    <Float64 name="gyrodometryThreshold" valueReference="58" causality="parameter" variability="fixed" start="0.01" declaredType="Float64_rad_s" description="Gyrodometry: the gyro&apos;s heading increment replaces the encoders&apos; over a sample in which their turn rates differ by more"/>
    <Float64 name="standstillTime" valueReference="59" causality="parameter" variability="fixed" start="5.0" declaredType="Float64_s" description="Time the robot stands before the path when the estimator reads the gyro, measuring its bias"/>
    <Float64 name="ekfEncoderNoise" valueReference="60" causality="parameter" variability="fixed" start="0.0001" declaredType="Float64_m" description="EKF: variance of a wheel&apos;s travel per metre travelled (m2/m)"/>
    <Float64 name="ekfGyroNoiseDensity" valueReference="61" causality="parameter" variability="fixed" start="0.0135" description="EKF: the gyro&apos;s white-noise density (deg/s/sqrt(Hz))"/>
    <Float64 name="ekfBiasRandomWalk" valueReference="62" causality="parameter" variability="fixed" start="0.001" description="EKF: the gyro bias&apos;s random walk (deg/s/sqrt(s))"/>
    <Int32 name="gainSchedule" valueReference="63" causality="parameter" variability="fixed" start="0" description="Gains: 0 k1, k2, k3 as given; 1 damping: k2 = (naturalFrequency / vr)^2, k3 = 2 dampingRatio naturalFrequency"/>
    <Float64 name="naturalFrequency" valueReference="64" causality="parameter" variability="fixed" start="2.0" declaredType="Float64_rad_s" description="Damping schedule: natural frequency of the lateral-heading loop"/>
    <Float64 name="dampingRatio" valueReference="65" causality="parameter" variability="fixed" start="0.8" description="Damping schedule: damping ratio of the lateral-heading loop"/>
    <Float64 name="gyroBias" valueReference="66" causality="output" variability="discrete" initial="calculated" declaredType="Float64_rad_s" description="The estimator&apos;s gyro bias: from the standstill, then the EKF&apos;s"/>
    <Float64 name="varianceX" valueReference="67" causality="output" variability="discrete" initial="calculated" declaredType="Float64_m2" description="EKF covariance of x"/>
    <Float64 name="varianceY" valueReference="68" causality="output" variability="discrete" initial="calculated" declaredType="Float64_m2" description="EKF covariance of y"/>
    <Float64 name="varianceTheta" valueReference="69" causality="output" variability="discrete" initial="calculated" declaredType="Float64_rad2" description="EKF covariance of theta"/>
    <Float64 name="varianceBias" valueReference="70" causality="output" variability="discrete" initial="calculated" declaredType="Float64_rad2_s2" description="EKF covariance of the gyro bias"/>
    <Float64 name="wheelRadiusRight" valueReference="71" causality="parameter" variability="fixed" start="0.051" declaredType="Float64_m" description="Right wheel radius r_R as calibrated (start: wheelRadius&apos;s default; set, it overrides wheelRadius for the right wheel)"/>
    <Float64 name="wheelRadiusLeft" valueReference="72" causality="parameter" variability="fixed" start="0.051" declaredType="Float64_m" description="Left wheel radius r_L as calibrated (start: wheelRadius&apos;s default; set, it overrides wheelRadius for the left wheel)"/>
    <Int32 name="speedProfile" valueReference="73" causality="parameter" variability="fixed" start="0" description="Speed profile along the path: 0 step (the paper&apos;s: vr steps to referenceSpeed and back to 0), 1 limited in acceleration, jerk, lateral acceleration and, with designFriction, the friction circle"/>
    <Float64 name="maxAcceleration" valueReference="74" causality="parameter" variability="fixed" start="0.15" declaredType="Float64_m_s2" description="Limited profile: largest acceleration along the path"/>
    <Float64 name="maxDeceleration" valueReference="75" causality="parameter" variability="fixed" start="0.15" declaredType="Float64_m_s2" description="Limited profile: largest deceleration along the path (positive)"/>
    <Float64 name="maxJerk" valueReference="76" causality="parameter" variability="fixed" start="1.0" declaredType="Float64_m_s3" description="Limited profile: largest jerk (the S-curve at start and stop)"/>
    <Float64 name="maxLateralAcceleration" valueReference="77" causality="parameter" variability="fixed" start="0.5" declaredType="Float64_m_s2" description="Limited profile: largest lateral acceleration vr^2 |curvature|"/>
    <Float64 name="designFriction" valueReference="78" causality="parameter" variability="fixed" start="0.0" description="Limited profile: the floor friction coefficient the profile is planned for (friction circle of radius frictionMargin designFriction g); 0: none"/>
    <Float64 name="frictionMargin" valueReference="79" causality="parameter" variability="fixed" start="0.5" description="Limited profile with designFriction: the share of the friction circle the profile may use"/>
    <Float64 name="scheduleFloorSpeed" valueReference="80" causality="parameter" variability="fixed" start="0.02" declaredType="Float64_m_s" description="Damping schedule with the limited profile: k2 is scheduled on max(vr, min(scheduleFloorSpeed, referenceSpeed))"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="35" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="36" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="37" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="38" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="39" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="40" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="41" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="42" dependencies="" dependenciesKind=""/>
    <Output valueReference="43" dependencies="" dependenciesKind=""/>
    <Output valueReference="44" dependencies="" dependenciesKind=""/>
    <Output valueReference="45" dependencies="" dependenciesKind=""/>
    <Output valueReference="46" dependencies="" dependenciesKind=""/>
    <Output valueReference="47" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="48" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="49" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="50" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="51" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="52" dependencies="" dependenciesKind=""/>
    <Output valueReference="66" dependencies="33 34 54" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="67" dependencies="33 34" dependenciesKind="dependent dependent"/>
    <Output valueReference="68" dependencies="33 34" dependenciesKind="dependent dependent"/>
    <Output valueReference="69" dependencies="33 34" dependenciesKind="dependent dependent"/>
    <Output valueReference="70" dependencies="33 34" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="38" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="39" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="41" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="42" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 53 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="43" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 53 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="44" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 53 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="45" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 53 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="46" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 53 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="47" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="48" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="49" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="50" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="51" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="52" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 53 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="66" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 54 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="67" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="68" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="69" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="70" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 53 55 56 57 58 59 60 61 62 63 64 65 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
