<?xml version="1.0" encoding="UTF-8"?>
<!-- The closed loop of the paper: AgvController drives AgvPlant (FMI 2.0), for libcosim / the Open Simulation Platform, written by agv-fmu-files from the tables of the models. The fixedStep algorithm of libcosim exchanges values Jacobi-style: the plant gets the commands of the previous counts, so the controller runs with commandDelaySamples = 1 (a command acts from the next sample, aimed at the pose predicted for then): the loop then ends as the native Gauss-Seidel one with the same setting. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.1</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="controller" source="AgvController.fmu" stepSize="0.1">
      <InitialValues>
        <InitialValue variable="commandDelaySamples">
          <Integer value="1"/>
        </InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="plant" source="AgvPlant.fmu" stepSize="0.1"/>
  </Simulators>
  <Connections>
    <VariableConnection>
      <Variable simulator="plant" name="encoderLeft"/>
      <Variable simulator="controller" name="encoderLeft"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="encoderRight"/>
      <Variable simulator="controller" name="encoderRight"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="gyroCounts"/>
      <Variable simulator="controller" name="gyroCounts"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="markerCount"/>
      <Variable simulator="controller" name="markerCount"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="markerId"/>
      <Variable simulator="controller" name="markerId"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="markerX"/>
      <Variable simulator="controller" name="markerX"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="markerY"/>
      <Variable simulator="controller" name="markerY"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="markerTheta"/>
      <Variable simulator="controller" name="markerTheta"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="markerCapturedAt"/>
      <Variable simulator="controller" name="markerCapturedAt"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="beaconEpoch"/>
      <Variable simulator="controller" name="beaconEpoch"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="beaconCapturedAt"/>
      <Variable simulator="controller" name="beaconCapturedAt"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="beaconRange1"/>
      <Variable simulator="controller" name="beaconRange1"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="beaconRange2"/>
      <Variable simulator="controller" name="beaconRange2"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="beaconRange3"/>
      <Variable simulator="controller" name="beaconRange3"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="beaconRange4"/>
      <Variable simulator="controller" name="beaconRange4"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="beaconRange5"/>
      <Variable simulator="controller" name="beaconRange5"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="beaconRange6"/>
      <Variable simulator="controller" name="beaconRange6"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="beaconRange7"/>
      <Variable simulator="controller" name="beaconRange7"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="beaconRange8"/>
      <Variable simulator="controller" name="beaconRange8"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="measuringLeft"/>
      <Variable simulator="controller" name="measuringLeft"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="plant" name="measuringRight"/>
      <Variable simulator="controller" name="measuringRight"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="controller" name="wheelSpeedRightCmd"/>
      <Variable simulator="plant" name="wheelSpeedRightCmd"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="controller" name="wheelSpeedLeftCmd"/>
      <Variable simulator="plant" name="wheelSpeedLeftCmd"/>
    </VariableConnection>
  </Connections>
</OspSystemStructure>
