<?xml version="1.0" encoding="utf-8"?>
<!--
  The whole coach on the complete track for libcosim (Open Simulation Platform), SPEC §9:
  WheelsetTrack.fmu (two rails, four wheelsets with bounce and roll, a Hertz contact per wheel)
  coupled to Coach.fmu (car body and two bogie frames with bounce, pitch and roll on the
  secondary suspension at each bogie side). Connected name to name at the eight primary
  suspensions, for i = 1…4 and side = left, right:

    WheelsetTrack.wheelset[i].side.suspensionForce → Coach.wheelset[i].side.suspensionForce   [N, downward +]
    Coach.wheelset[i].side.bogieVelocity           → WheelsetTrack.wheelset[i].side.bogieVelocity    [m/s, downward +]
    Coach.wheelset[i].side.bogieDisplacement       → WheelsetTrack.wheelset[i].side.bogieDisplacement [m, downward +]
    Coach.wheelset[i].side.staticLoad              → WheelsetTrack.wheelset[i].side.staticLoad       [N]

  The same system as ../OspSystemStructure.xml (the half coach on one rail), with both sides:
  see there for the power bonds (here eight, wheelset[i].side.primarySuspension, the velocity
  connection first, then the force connection), for libcosim 0.11.2's refusal of more than one
  bond and what examples/cosim.py does about it, and for how cosim.py writes a run's copy of this
  file (the FMUs beside it, WheelsetTrack.fmu as the host's copy that declares the Enumeration
  parameters it sets as Integer, the run's parameters as InitialValues, the two
  OspModelDescription files beside this one named after each FMU's modelName).

  The sources are relative to this file: the FMUs where the README's build command (cargo run
  of the package fmu-build, release profile) leaves them, target/fmu/. Times in seconds. The
  default here is the fixed-step (Jacobi) master at 0.1 ms, the FMUs' own solver.timeStep; every
  parameter and unconnected input of WheelsetTrack at its FMU default (note: its
  wheelset[1].left.flat.depth defaults to the paper's 0.2 mm flat; cosim.py sets every flat).
-->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.0001</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="WheelsetTrack" source="../../../target/fmu/WheelsetTrack.fmu"/>
        <!--
          Coach's interface Jacobian (SPEC §10), per side: inside each communication step its
          bogie frames feel P = P_n + k_c (z_b - z_b,n) + c_c (v_b - v_b,n) instead of the held
          suspension force P_n, anchored at the bogie motion of the previous communication point
          (right for Jacobi masters: libcosim's fixed step). k_c, c_c are WheelsetTrack's
          directional derivatives d wheelset[i].side.suspensionForce / d wheelset[i].side.bogieDisplacement
          and / d wheelset[i].side.bogieVelocity, the primary suspension of each side,
          k_r = 2.21e6 N/m, c_r = 165.96e3 N s/m (0 for every one: plain Jacobi).
          examples/cosim.py does not use these numbers: it reads k_c, c_c from WheelsetTrack.fmu
          (fmi2GetDirectionalDerivative with the run's settings) and writes them into its copy.
        -->
        <Simulator name="Coach" source="../../../target/fmu/Coach.fmu">
            <InitialValues>
                <InitialValue variable="wheelset[1].left.couplingStiffness"><Real value="2.21e6"/></InitialValue>
                <InitialValue variable="wheelset[1].left.couplingDamping"><Real value="165.96e3"/></InitialValue>
                <InitialValue variable="wheelset[1].right.couplingStiffness"><Real value="2.21e6"/></InitialValue>
                <InitialValue variable="wheelset[1].right.couplingDamping"><Real value="165.96e3"/></InitialValue>
                <InitialValue variable="wheelset[2].left.couplingStiffness"><Real value="2.21e6"/></InitialValue>
                <InitialValue variable="wheelset[2].left.couplingDamping"><Real value="165.96e3"/></InitialValue>
                <InitialValue variable="wheelset[2].right.couplingStiffness"><Real value="2.21e6"/></InitialValue>
                <InitialValue variable="wheelset[2].right.couplingDamping"><Real value="165.96e3"/></InitialValue>
                <InitialValue variable="wheelset[3].left.couplingStiffness"><Real value="2.21e6"/></InitialValue>
                <InitialValue variable="wheelset[3].left.couplingDamping"><Real value="165.96e3"/></InitialValue>
                <InitialValue variable="wheelset[3].right.couplingStiffness"><Real value="2.21e6"/></InitialValue>
                <InitialValue variable="wheelset[3].right.couplingDamping"><Real value="165.96e3"/></InitialValue>
                <InitialValue variable="wheelset[4].left.couplingStiffness"><Real value="2.21e6"/></InitialValue>
                <InitialValue variable="wheelset[4].left.couplingDamping"><Real value="165.96e3"/></InitialValue>
                <InitialValue variable="wheelset[4].right.couplingStiffness"><Real value="2.21e6"/></InitialValue>
                <InitialValue variable="wheelset[4].right.couplingDamping"><Real value="165.96e3"/></InitialValue>
            </InitialValues>
        </Simulator>
    </Simulators>
    <Connections>
        <!-- wheelset 1, left -->
        <VariableConnection powerBond="wheelset[1].left.primarySuspension">
            <Variable simulator="Coach" name="wheelset[1].left.bogieVelocity" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[1].left.bogieVelocity" causality="input"/>
        </VariableConnection>
        <VariableConnection powerBond="wheelset[1].left.primarySuspension">
            <Variable simulator="WheelsetTrack" name="wheelset[1].left.suspensionForce" causality="output"/>
            <Variable simulator="Coach" name="wheelset[1].left.suspensionForce" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[1].left.bogieDisplacement" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[1].left.bogieDisplacement" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[1].left.staticLoad" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[1].left.staticLoad" causality="input"/>
        </VariableConnection>
        <!-- wheelset 1, right -->
        <VariableConnection powerBond="wheelset[1].right.primarySuspension">
            <Variable simulator="Coach" name="wheelset[1].right.bogieVelocity" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[1].right.bogieVelocity" causality="input"/>
        </VariableConnection>
        <VariableConnection powerBond="wheelset[1].right.primarySuspension">
            <Variable simulator="WheelsetTrack" name="wheelset[1].right.suspensionForce" causality="output"/>
            <Variable simulator="Coach" name="wheelset[1].right.suspensionForce" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[1].right.bogieDisplacement" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[1].right.bogieDisplacement" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[1].right.staticLoad" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[1].right.staticLoad" causality="input"/>
        </VariableConnection>
        <!-- wheelset 2, left -->
        <VariableConnection powerBond="wheelset[2].left.primarySuspension">
            <Variable simulator="Coach" name="wheelset[2].left.bogieVelocity" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[2].left.bogieVelocity" causality="input"/>
        </VariableConnection>
        <VariableConnection powerBond="wheelset[2].left.primarySuspension">
            <Variable simulator="WheelsetTrack" name="wheelset[2].left.suspensionForce" causality="output"/>
            <Variable simulator="Coach" name="wheelset[2].left.suspensionForce" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[2].left.bogieDisplacement" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[2].left.bogieDisplacement" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[2].left.staticLoad" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[2].left.staticLoad" causality="input"/>
        </VariableConnection>
        <!-- wheelset 2, right -->
        <VariableConnection powerBond="wheelset[2].right.primarySuspension">
            <Variable simulator="Coach" name="wheelset[2].right.bogieVelocity" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[2].right.bogieVelocity" causality="input"/>
        </VariableConnection>
        <VariableConnection powerBond="wheelset[2].right.primarySuspension">
            <Variable simulator="WheelsetTrack" name="wheelset[2].right.suspensionForce" causality="output"/>
            <Variable simulator="Coach" name="wheelset[2].right.suspensionForce" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[2].right.bogieDisplacement" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[2].right.bogieDisplacement" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[2].right.staticLoad" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[2].right.staticLoad" causality="input"/>
        </VariableConnection>
        <!-- wheelset 3, left -->
        <VariableConnection powerBond="wheelset[3].left.primarySuspension">
            <Variable simulator="Coach" name="wheelset[3].left.bogieVelocity" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[3].left.bogieVelocity" causality="input"/>
        </VariableConnection>
        <VariableConnection powerBond="wheelset[3].left.primarySuspension">
            <Variable simulator="WheelsetTrack" name="wheelset[3].left.suspensionForce" causality="output"/>
            <Variable simulator="Coach" name="wheelset[3].left.suspensionForce" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[3].left.bogieDisplacement" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[3].left.bogieDisplacement" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[3].left.staticLoad" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[3].left.staticLoad" causality="input"/>
        </VariableConnection>
        <!-- wheelset 3, right -->
        <VariableConnection powerBond="wheelset[3].right.primarySuspension">
            <Variable simulator="Coach" name="wheelset[3].right.bogieVelocity" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[3].right.bogieVelocity" causality="input"/>
        </VariableConnection>
        <VariableConnection powerBond="wheelset[3].right.primarySuspension">
            <Variable simulator="WheelsetTrack" name="wheelset[3].right.suspensionForce" causality="output"/>
            <Variable simulator="Coach" name="wheelset[3].right.suspensionForce" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[3].right.bogieDisplacement" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[3].right.bogieDisplacement" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[3].right.staticLoad" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[3].right.staticLoad" causality="input"/>
        </VariableConnection>
        <!-- wheelset 4, left -->
        <VariableConnection powerBond="wheelset[4].left.primarySuspension">
            <Variable simulator="Coach" name="wheelset[4].left.bogieVelocity" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[4].left.bogieVelocity" causality="input"/>
        </VariableConnection>
        <VariableConnection powerBond="wheelset[4].left.primarySuspension">
            <Variable simulator="WheelsetTrack" name="wheelset[4].left.suspensionForce" causality="output"/>
            <Variable simulator="Coach" name="wheelset[4].left.suspensionForce" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[4].left.bogieDisplacement" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[4].left.bogieDisplacement" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[4].left.staticLoad" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[4].left.staticLoad" causality="input"/>
        </VariableConnection>
        <!-- wheelset 4, right -->
        <VariableConnection powerBond="wheelset[4].right.primarySuspension">
            <Variable simulator="Coach" name="wheelset[4].right.bogieVelocity" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[4].right.bogieVelocity" causality="input"/>
        </VariableConnection>
        <VariableConnection powerBond="wheelset[4].right.primarySuspension">
            <Variable simulator="WheelsetTrack" name="wheelset[4].right.suspensionForce" causality="output"/>
            <Variable simulator="Coach" name="wheelset[4].right.suspensionForce" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[4].right.bogieDisplacement" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[4].right.bogieDisplacement" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Coach" name="wheelset[4].right.staticLoad" causality="output"/>
            <Variable simulator="WheelsetTrack" name="wheelset[4].right.staticLoad" causality="input"/>
        </VariableConnection>
    </Connections>
    <!--
      ECCO (Algorithm ecco): as ../OspSystemStructure.xml, over the eight bonds. Not calibrated
      against these FMUs yet.
    -->
    <EccoConfiguration>
        <SafetyFactor>0.8</SafetyFactor>
        <StepSize>0.0001</StepSize>
        <MinimumStepSize>0.0001</MinimumStepSize>
        <MaximumStepSize>0.002</MaximumStepSize>
        <MinimumChangeRate>0.2</MinimumChangeRate>
        <MaximumChangeRate>1.5</MaximumChangeRate>
        <ProportionalGain>0.2</ProportionalGain>
        <IntegralGain>0.15</IntegralGain>
        <RelativeTolerance>1e-3</RelativeTolerance>
        <AbsoluteTolerance>1e-2</AbsoluteTolerance>
    </EccoConfiguration>
</OspSystemStructure>
