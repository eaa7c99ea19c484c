<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AgvController" guid="{980bf67c-1290-58f8-8104-adafa161aafb}" description="Lyapunov trajectory-tracking controller of a differential-drive AGV (eta^3 path, eq. 10, odometry eq. 13)" generationTool="agv cargo xtask fmu" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AgvController" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" canBeInstantiatedOnlyOncePerProcess="false"/>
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
    <Unit name="m.rad">
      <BaseUnit m="1" rad="1"/>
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
  <LogCategories>
    <Category name="logEvents" description="Initialization, steps and other events (with debug logging on)"/>
    <Category name="logStatusWarning" description="Calls answered with a warning"/>
    <Category name="logStatusDiscard" description="Steps discarded"/>
    <Category name="logStatusError" description="Calls refused or failed, with the reason"/>
    <Category name="logStatusFatal" description="Unrecoverable errors"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="49.03693706141398" stepSize="0.1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="k1" valueReference="0" causality="parameter" variability="fixed" description="Gain k1 of the control law (eq. 10): tangential error to speed">
      <Real start="9.0" unit="1/s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="k2" valueReference="1" causality="parameter" variability="fixed" description="Gain k2 of the control law (eq. 10): lateral error times vr to turn rate">
      <Real start="4000.0" unit="1/m2"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="k3" valueReference="2" causality="parameter" variability="fixed" description="Gain k3 of the control law (eq. 10): heading error to turn rate">
      <Real start="1.0" unit="1/s"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="wheelRadius" valueReference="3" causality="parameter" variability="fixed" description="Nominal wheel radius r (eq. 4, 11, 12)">
      <Real start="0.051" unit="m"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="halfTrack" valueReference="4" causality="parameter" variability="fixed" description="Nominal half track b: distance of each drive wheel from C (eq. 4, 12)">
      <Real start="0.12" unit="m"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="sampleTime" valueReference="5" causality="parameter" variability="fixed" description="Sample time Ts of the controller and odometry (eq. 13); samples at startTime + k Ts">
      <Real start="0.1" unit="s"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="referenceSpeed" valueReference="6" causality="parameter" variability="fixed" description="Speed vr of the reference point along the path (eq. 5): constant with speedProfile 0, the cruise speed of the limited profile with 1">
      <Real start="0.05" unit="m/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="vMax" valueReference="7" causality="parameter" variability="fixed" description="Limit on |v|">
      <Real start="0.2" unit="m/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="wMax" valueReference="8" causality="parameter" variability="fixed" description="Limit on |w|">
      <Real start="0.785" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="encoderCountsPerRev" valueReference="9" causality="parameter" variability="fixed" description="Encoder counts per wheel revolution (eq. 11, 12)">
      <Integer start="3200"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="startX" valueReference="10" causality="parameter" variability="fixed" description="Path start A, x">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="startY" valueReference="11" causality="parameter" variability="fixed" description="Path start A, y">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="startTheta" valueReference="12" causality="parameter" variability="fixed" description="Path start A, heading">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="goalX" valueReference="13" causality="parameter" variability="fixed" description="Path goal B, x">
      <Real start="1.4" unit="m"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="goalY" valueReference="14" causality="parameter" variability="fixed" description="Path goal B, y">
      <Real start="1.4" unit="m"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="goalTheta" valueReference="15" causality="parameter" variability="fixed" description="Path goal B, heading">
      <Real start="0.2617993877991494" unit="rad"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="eta1" valueReference="16" causality="parameter" variability="fixed" description="eta^3-spline shape: path speed |p&apos;| at A (&gt; 0; default |AB| of the default poses)">
      <Real start="1.979898987322333" unit="m"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="eta2" valueReference="17" causality="parameter" variability="fixed" description="eta^3-spline shape: path speed |p&apos;| at B (&gt; 0; default |AB| of the default poses)">
      <Real start="1.979898987322333" unit="m"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="eta3" valueReference="18" causality="parameter" variability="fixed" description="eta^3-spline shape: tangential p&apos;&apos; at A">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="eta4" valueReference="19" causality="parameter" variability="fixed" description="eta^3-spline shape: tangential p&apos;&apos; at B">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="eta5" valueReference="20" causality="parameter" variability="fixed" description="eta^3-spline shape: tangential p&apos;&apos;&apos; at A">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="eta6" valueReference="21" causality="parameter" variability="fixed" description="eta^3-spline shape: tangential p&apos;&apos;&apos; at B">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="startCurvature" valueReference="22" causality="parameter" variability="fixed" description="Path curvature at A">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="goalCurvature" valueReference="23" causality="parameter" variability="fixed" description="Path curvature at B">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="startCurvatureRate" valueReference="24" causality="parameter" variability="fixed" description="Path curvature derivative dkappa/ds at A">
      <Real start="0.0" unit="1/m2"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="goalCurvatureRate" valueReference="25" causality="parameter" variability="fixed" description="Path curvature derivative dkappa/ds at B">
      <Real start="0.0" unit="1/m2"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="initialX" valueReference="26" causality="parameter" variability="fixed" description="Initial pose estimate of the odometry, x (eq. 13)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="initialY" valueReference="27" causality="parameter" variability="fixed" description="Initial pose estimate of the odometry, y (eq. 13)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="initialTheta" valueReference="28" causality="parameter" variability="fixed" description="Initial pose estimate of the odometry, heading (eq. 13)">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="odometryMethod" valueReference="29" causality="parameter" variability="fixed" description="Odometry update: 0 Euler (eq. 13), 1 midpoint, 2 exact arc">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="limitMode" valueReference="30" causality="parameter" variability="fixed" description="Limits: 0 clip v and w each, 1 scale (v, w) together (keeps w/v)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="encoderLeft" valueReference="31" causality="input" variability="discrete" description="Cumulative encoder count of the left wheel (wraps around)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="encoderRight" valueReference="32" causality="input" variability="discrete" description="Cumulative encoder count of the right wheel (wraps around)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="wheelSpeedRightCmd" valueReference="33" causality="output" variability="discrete" initial="calculated" description="Right wheel speed command, (v + b w) / r (eq. 4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="wheelSpeedLeftCmd" valueReference="34" causality="output" variability="discrete" initial="calculated" description="Left wheel speed command, (v - b w) / r (eq. 4)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="vCmd" valueReference="35" causality="output" variability="discrete" initial="calculated" description="Speed command v after the limits (eq. 10)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="wCmd" valueReference="36" causality="output" variability="discrete" initial="calculated" description="Turn-rate command w after the limits (eq. 10)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="xEst" valueReference="37" causality="output" variability="discrete" initial="calculated" description="Odometry estimate x (eq. 13)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="yEst" valueReference="38" causality="output" variability="discrete" initial="calculated" description="Odometry estimate y (eq. 13)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="thetaEst" valueReference="39" causality="output" variability="discrete" initial="calculated" description="Odometry estimate of the heading, unwrapped (eq. 13)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="refX" valueReference="40" causality="output" variability="discrete" initial="calculated" description="Reference point R, x (eq. 5)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="refY" valueReference="41" causality="output" variability="discrete" initial="calculated" description="Reference point R, y (eq. 5)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="refTheta" valueReference="42" causality="output" variability="discrete" initial="calculated" description="Reference heading theta_r: the path tangent (eq. 5)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="refV" valueReference="43" causality="output" variability="discrete" initial="calculated" description="Reference speed vr; 0 once the goal is reached (eq. 5)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="refW" valueReference="44" causality="output" variability="discrete" initial="calculated" description="Reference turn rate wr = curvature * vr (eq. 5)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="e1" valueReference="45" causality="output" variability="discrete" initial="calculated" description="Tangential tracking error (eq. 6)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="e2" valueReference="46" causality="output" variability="discrete" initial="calculated" description="Lateral tracking error (eq. 6)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="e3" valueReference="47" causality="output" variability="discrete" initial="calculated" description="Heading tracking error, wrapped to (-pi, pi] (eq. 6)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="lyapunov" valueReference="48" causality="output" variability="discrete" initial="calculated" description="Lyapunov function V (eq. 8)">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="limitActive" valueReference="49" causality="output" variability="discrete" initial="calculated" description="True when |v| &gt; vMax or |w| &gt; wMax before the limits">
      <Boolean/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="finished" valueReference="50" causality="output" variability="discrete" initial="calculated" description="True once the reference has reached the goal">
      <Boolean/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="commandDelaySamples" valueReference="51" causality="parameter" variability="fixed" description="Samples before a command acts: 0 the paper&apos;s timing; 1 it acts from the next sample (a Jacobi master, a bus), and the controller aims it at its pose predicted one sample ahead: outputs then no longer change with the counts set at that point">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="gyroCounts" valueReference="52" causality="input" variability="discrete" description="The gyro&apos;s running sum of output words (LSB, wraps around): AgvPlant&apos;s gyroCounts">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="estimator" valueReference="53" causality="parameter" variability="fixed" description="Pose estimator: 0 encoders (eq. 11-13), 1 gyrodometry (Borenstein and Feng 1996), 2 EKF over (x, y, theta, gyro bias and scale error, the counts&apos; quantisation)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="gyroLsbPerDps" valueReference="54" causality="parameter" variability="fixed" description="The gyro&apos;s output scale (LSB per deg/s), as AgvPlant&apos;s gyroLsbPerDps">
      <Real start="1000.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="gyroOutputRate" valueReference="55" causality="parameter" variability="fixed" description="The gyro&apos;s output data rate, as AgvPlant&apos;s gyroOutputRate">
      <Real start="1000.0" unit="Hz"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="gyrodometryThreshold" valueReference="56" causality="parameter" variability="fixed" description="Gyrodometry: the gyro&apos;s heading increment replaces the encoders&apos; over a sample in which their turn rates differ by more">
      <Real start="0.01" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="standstillTime" valueReference="57" causality="parameter" variability="fixed" description="Time the robot stands before the path when the estimator reads the gyro, measuring its bias">
      <Real start="5.0" unit="s"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="ekfEncoderNoise" valueReference="58" causality="parameter" variability="fixed" description="EKF: slip, the variance of a wheel&apos;s ground travel against its encoder&apos;s per metre travelled (m2/m)">
      <Real start="1e-5" unit="m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="ekfGyroNoiseDensity" valueReference="59" causality="parameter" variability="fixed" description="EKF: the gyro&apos;s angle random walk (deg/s/sqrt(Hz)), as AgvPlant&apos;s gyroNoiseDensity">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="ekfBiasRandomWalk" valueReference="60" causality="parameter" variability="fixed" description="EKF: the gyro bias&apos;s random walk (deg/s/sqrt(s)): AgvPlant&apos;s gyroBiasInstability / 0.6174 * sqrt(2 / gyroBiasCorrelationTime)">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="gainSchedule" valueReference="61" causality="parameter" variability="fixed" description="Gains: 0 k1, k2, k3 as given; 1 damping: k2 and k3 that place the sampled loop&apos;s poles at naturalFrequency and dampingRatio">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="naturalFrequency" valueReference="62" causality="parameter" variability="fixed" description="Damping schedule: natural frequency of the lateral-heading loop">
      <Real start="2.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="dampingRatio" valueReference="63" causality="parameter" variability="fixed" description="Damping schedule: damping ratio of the lateral-heading loop">
      <Real start="0.8"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="gyroBias" valueReference="64" causality="output" variability="discrete" initial="calculated" description="The estimator&apos;s gyro bias: from the standstill, then the EKF&apos;s">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="varianceX" valueReference="65" causality="output" variability="discrete" initial="calculated" description="EKF covariance of x">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="varianceY" valueReference="66" causality="output" variability="discrete" initial="calculated" description="EKF covariance of y">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="varianceTheta" valueReference="67" causality="output" variability="discrete" initial="calculated" description="EKF covariance of theta">
      <Real unit="rad2"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="varianceBias" valueReference="68" causality="output" variability="discrete" initial="calculated" description="EKF covariance of the gyro bias">
      <Real unit="rad2/s2"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="wheelRadiusRight" valueReference="69" causality="parameter" variability="fixed" description="Right wheel radius r_R as calibrated (start: wheelRadius&apos;s default; set, it overrides wheelRadius for the right wheel)">
      <Real start="0.051" unit="m"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="wheelRadiusLeft" valueReference="70" causality="parameter" variability="fixed" description="Left wheel radius r_L as calibrated (start: wheelRadius&apos;s default; set, it overrides wheelRadius for the left wheel)">
      <Real start="0.051" unit="m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="speedProfile" valueReference="71" causality="parameter" variability="fixed" description="Speed profile along the path: 0 step (the paper&apos;s: vr steps to referenceSpeed and back to 0), 1 limited in acceleration, jerk, lateral acceleration and, with designFriction, the friction circle">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="maxAcceleration" valueReference="72" causality="parameter" variability="fixed" description="Limited profile: largest acceleration along the path">
      <Real start="0.15" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="maxDeceleration" valueReference="73" causality="parameter" variability="fixed" description="Limited profile: largest deceleration along the path (positive)">
      <Real start="0.15" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="maxJerk" valueReference="74" causality="parameter" variability="fixed" description="Limited profile: largest jerk (the S-curve at start and stop)">
      <Real start="1.0" unit="m/s3"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="maxLateralAcceleration" valueReference="75" causality="parameter" variability="fixed" description="Limited profile: largest lateral acceleration vr^2 |curvature|">
      <Real start="0.5" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="designFriction" valueReference="76" causality="parameter" variability="fixed" description="Limited profile: the floor friction coefficient the profile is planned for (friction circle of radius frictionMargin designFriction g); 0: none">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="frictionMargin" valueReference="77" causality="parameter" variability="fixed" description="Limited profile with designFriction: the share of the friction circle the profile may use">
      <Real start="0.5"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="scheduleFloorSpeed" valueReference="78" causality="parameter" variability="fixed" description="Damping schedule with the limited profile: k2 is scheduled on max(vr, min(scheduleFloorSpeed, referenceSpeed))">
      <Real start="0.02" unit="m/s"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="covarianceXY" valueReference="79" causality="output" variability="discrete" initial="calculated" description="EKF covariance of x and y">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="covarianceXTheta" valueReference="80" causality="output" variability="discrete" initial="calculated" description="EKF covariance of x and theta">
      <Real unit="m.rad"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="covarianceYTheta" valueReference="81" causality="output" variability="discrete" initial="calculated" description="EKF covariance of y and theta">
      <Real unit="m.rad"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="gyroInnovation" valueReference="82" causality="output" variability="discrete" initial="calculated" description="EKF: the gyro&apos;s angle over the sample minus the predicted one (0 for the other estimators)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="gyroInnovationVariance" valueReference="83" causality="output" variability="discrete" initial="calculated" description="EKF: the variance the filter expects of gyroInnovation; their NIS is gyroInnovation^2 / gyroInnovationVariance">
      <Real unit="rad2"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="ekfGyroScaleSigma" valueReference="84" causality="parameter" variability="fixed" description="EKF: prior standard deviation of the gyro&apos;s scale error (fraction), as AgvPlant&apos;s |gyroScaleError|">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="ekfSlipGate" valueReference="85" causality="parameter" variability="fixed" description="EKF: NIS above which a sample is taken as slip and its slip noise inflated (6.63: chi-square(1)&apos;s 99 % point)">
      <Real start="6.63"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="gyroScaleError" valueReference="86" causality="output" variability="discrete" initial="calculated" description="EKF: the gyro&apos;s scale error as estimated (the gyro reads 1 + this times the rate)">
      <Real/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="varianceScale" valueReference="87" causality="output" variability="discrete" initial="calculated" description="EKF covariance of the gyro scale error">
      <Real/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="ekfRadiusRatioSigma" valueReference="88" causality="parameter" variability="fixed" description="EKF: prior standard deviation of the right wheel&apos;s radius error against the left&apos;s (fraction)">
      <Real start="0.005"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="radiusRatioError" valueReference="89" causality="output" variability="discrete" initial="calculated" description="EKF: the right wheel&apos;s radius error against the left&apos;s as estimated (fraction)">
      <Real/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="varianceRadiusRatio" valueReference="90" causality="output" variability="discrete" initial="calculated" description="EKF covariance of the radius ratio error">
      <Real/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="slipGated" valueReference="91" causality="output" variability="discrete" initial="calculated" description="EKF: true when the sample&apos;s innovation failed the slip gate">
      <Boolean/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="markerGridSpacing" valueReference="92" causality="parameter" variability="fixed" description="Floor markers: a rectangular grid of codes heading along +x, this far apart (0: no markers); ids count row by row from 1 (column c, row r from 0: 1 + r markerGridColumns + c)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="markerGridColumns" valueReference="93" causality="parameter" variability="fixed" description="Floor markers along x">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="markerGridRows" valueReference="94" causality="parameter" variability="fixed" description="Floor markers along y">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="markerGridX" valueReference="95" causality="parameter" variability="fixed" description="x of the grid&apos;s first marker (id 1)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="markerGridY" valueReference="96" causality="parameter" variability="fixed" description="y of the grid&apos;s first marker (id 1)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="beaconCount" valueReference="97" causality="parameter" variability="fixed" description="Ultrasonic beacons: slots 1 to this (at most 8) hold one, in the order of the receiver&apos;s ranges">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="beacon1X" valueReference="98" causality="parameter" variability="fixed" description="x of beacon 1 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="beacon1Y" valueReference="99" causality="parameter" variability="fixed" description="y of beacon 1 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="beacon1Height" valueReference="100" causality="parameter" variability="fixed" description="Height of beacon 1 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="beacon2X" valueReference="101" causality="parameter" variability="fixed" description="x of beacon 2 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="beacon2Y" valueReference="102" causality="parameter" variability="fixed" description="y of beacon 2 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="beacon2Height" valueReference="103" causality="parameter" variability="fixed" description="Height of beacon 2 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="beacon3X" valueReference="104" causality="parameter" variability="fixed" description="x of beacon 3 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="beacon3Y" valueReference="105" causality="parameter" variability="fixed" description="y of beacon 3 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="beacon3Height" valueReference="106" causality="parameter" variability="fixed" description="Height of beacon 3 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="beacon4X" valueReference="107" causality="parameter" variability="fixed" description="x of beacon 4 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="beacon4Y" valueReference="108" causality="parameter" variability="fixed" description="y of beacon 4 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="beacon4Height" valueReference="109" causality="parameter" variability="fixed" description="Height of beacon 4 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="beacon5X" valueReference="110" causality="parameter" variability="fixed" description="x of beacon 5 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="beacon5Y" valueReference="111" causality="parameter" variability="fixed" description="y of beacon 5 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="beacon5Height" valueReference="112" causality="parameter" variability="fixed" description="Height of beacon 5 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="beacon6X" valueReference="113" causality="parameter" variability="fixed" description="x of beacon 6 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="beacon6Y" valueReference="114" causality="parameter" variability="fixed" description="y of beacon 6 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="beacon6Height" valueReference="115" causality="parameter" variability="fixed" description="Height of beacon 6 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="beacon7X" valueReference="116" causality="parameter" variability="fixed" description="x of beacon 7 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="beacon7Y" valueReference="117" causality="parameter" variability="fixed" description="y of beacon 7 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="beacon7Height" valueReference="118" causality="parameter" variability="fixed" description="Height of beacon 7 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="beacon8X" valueReference="119" causality="parameter" variability="fixed" description="x of beacon 8 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="beacon8Y" valueReference="120" causality="parameter" variability="fixed" description="y of beacon 8 (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="beacon8Height" valueReference="121" causality="parameter" variability="fixed" description="Height of beacon 8 above the receiver (m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="markerCount" valueReference="122" causality="input" variability="discrete" description="Marker readings so far, AgvPlant&apos;s: a new count is a new reading">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="markerId" valueReference="123" causality="input" variability="discrete" description="The id of the latest marker read (on the map: markerGrid*)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="markerX" valueReference="124" causality="input" variability="continuous" description="The reader&apos;s x in the latest marker&apos;s frame">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="markerY" valueReference="125" causality="input" variability="continuous" description="The reader&apos;s y in the latest marker&apos;s frame">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="markerTheta" valueReference="126" causality="input" variability="continuous" description="The reader&apos;s heading in the latest marker&apos;s frame">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="markerCapturedAt" valueReference="127" causality="input" variability="continuous" description="When the latest marker reading was taken">
      <Real start="0.0" unit="s"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="beaconEpoch" valueReference="128" causality="input" variability="discrete" description="Beacon epochs so far, AgvPlant&apos;s: a new count is a new epoch">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="beaconCapturedAt" valueReference="129" causality="input" variability="continuous" description="When the latest epoch&apos;s pulses were sent">
      <Real start="0.0" unit="s"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="beaconRange1" valueReference="130" causality="input" variability="continuous" description="The range to beacon 0 + 1 at the latest epoch, 0 for none: AgvPlant&apos;s of that name">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="beaconRange2" valueReference="131" causality="input" variability="continuous" description="The range to beacon 1 + 1 at the latest epoch, 0 for none: AgvPlant&apos;s of that name">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="beaconRange3" valueReference="132" causality="input" variability="continuous" description="The range to beacon 2 + 1 at the latest epoch, 0 for none: AgvPlant&apos;s of that name">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="beaconRange4" valueReference="133" causality="input" variability="continuous" description="The range to beacon 3 + 1 at the latest epoch, 0 for none: AgvPlant&apos;s of that name">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="beaconRange5" valueReference="134" causality="input" variability="continuous" description="The range to beacon 4 + 1 at the latest epoch, 0 for none: AgvPlant&apos;s of that name">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="beaconRange6" valueReference="135" causality="input" variability="continuous" description="The range to beacon 5 + 1 at the latest epoch, 0 for none: AgvPlant&apos;s of that name">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="beaconRange7" valueReference="136" causality="input" variability="continuous" description="The range to beacon 6 + 1 at the latest epoch, 0 for none: AgvPlant&apos;s of that name">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="beaconRange8" valueReference="137" causality="input" variability="continuous" description="The range to beacon 7 + 1 at the latest epoch, 0 for none: AgvPlant&apos;s of that name">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="measuringLeft" valueReference="138" causality="input" variability="discrete" description="Cumulative left measuring-wheel encoder count (wraps around)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="measuringRight" valueReference="139" causality="input" variability="discrete" description="Cumulative right measuring-wheel encoder count (wraps around)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="odometrySource" valueReference="140" causality="parameter" variability="fixed" description="Encoders the odometry reads: 0 the drive wheels&apos; (encoderLeft, encoderRight), 1 the measuring wheels&apos; (measuringLeft, measuringRight)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="measuringWheelRadius" valueReference="141" causality="parameter" variability="fixed" description="Measuring wheels&apos; radius as calibrated">
      <Real start="0.03" unit="m"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="measuringHalfTrack" valueReference="142" causality="parameter" variability="fixed" description="Measuring wheels&apos; distance from C along the axle">
      <Real start="0.17" unit="m"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="measuringCountsPerRev" valueReference="143" causality="parameter" variability="fixed" description="Measuring wheels&apos; encoder counts per revolution">
      <Integer start="8192"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="ekfMarkerPositionSigma" valueReference="144" causality="parameter" variability="fixed" description="EKF: standard deviation of each position coordinate of a marker fix (the reader&apos;s and the survey&apos;s)">
      <Real start="0.0005" unit="m"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="ekfMarkerAngleSigma" valueReference="145" causality="parameter" variability="fixed" description="EKF: standard deviation of a marker fix&apos;s heading">
      <Real start="0.0017453292519943296" unit="rad"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="ekfMarkerGate" valueReference="146" causality="parameter" variability="fixed" description="EKF: NIS above which a marker fix is rejected as an outlier (11.34: chi-square(3)&apos;s 99 % point)">
      <Real start="11.34"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="ekfBeaconRangeSigma" valueReference="147" causality="parameter" variability="fixed" description="EKF: standard deviation of a beacon range">
      <Real start="0.01" unit="m"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="ekfBeaconGate" valueReference="148" causality="parameter" variability="fixed" description="EKF: NIS above which a beacon range is rejected as an echo (6.63: chi-square(1)&apos;s 99 % point)">
      <Real start="6.63"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="ekfAlongSlipNoise" valueReference="149" causality="parameter" variability="fixed" description="EKF: along-track slip common to both wheels, the variance of C&apos;s travel per metre travelled (m2/m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="ekfLateralSlipNoise" valueReference="150" causality="parameter" variability="fixed" description="EKF: lateral slip, the variance of C&apos;s sideways travel per metre travelled (m2/m)">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="ekfTurnScaleSigma" valueReference="151" causality="parameter" variability="fixed" description="EKF: prior standard deviation of the turn&apos;s scale error, the chassis&apos; turn against the encoders&apos; (fraction)">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="ekfTurnScaleWalk" valueReference="152" causality="parameter" variability="fixed" description="EKF: random walk of the turn&apos;s scale error per radian the encoders turn (1/sqrt(rad))">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="ekfTravelScaleSigma" valueReference="153" causality="parameter" variability="fixed" description="EKF: prior standard deviation of the travel&apos;s scale error, C&apos;s travel against the encoders&apos; (fraction)">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="turnScaleError" valueReference="154" causality="output" variability="discrete" initial="calculated" description="EKF: the turn&apos;s scale error as estimated (the chassis turns 1 + this times the encoders&apos; turn)">
      <Real/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="varianceTurnScale" valueReference="155" causality="output" variability="discrete" initial="calculated" description="EKF covariance of the turn&apos;s scale error">
      <Real/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="travelScaleError" valueReference="156" causality="output" variability="discrete" initial="calculated" description="EKF: the travel&apos;s scale error as estimated (C travels 1 + this times the encoders&apos; mean)">
      <Real/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="varianceTravelScale" valueReference="157" causality="output" variability="discrete" initial="calculated" description="EKF covariance of the travel&apos;s scale error">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="65" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="32 33 53 139 140" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="32 33 53 139 140" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="32 33 53 139 140" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="32 33 53 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 52 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 52 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 52 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 52 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 52 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 52 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 52 53 54 55 56 57 58 59 60 61 62 63 64 70 71 72 73 74 75 76 77 78 79 85 86 89 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
