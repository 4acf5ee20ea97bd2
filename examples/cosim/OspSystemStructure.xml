<?xml version="1.0" encoding="utf-8"?>
<!--
  The coach on the track for libcosim (Open Simulation Platform): WheelRail4.fmu (the track and
  the four wheels) coupled to Vehicle.fmu (the half coach: car body and two bogie frames on the
  secondary suspension), SPEC §7.3. Connected name to name, for i = 1…4:

    WheelRail4.wheel[i].suspensionForce   → Vehicle.wheel[i].suspensionForce     [N, downward +]
    Vehicle.wheel[i].bogieVelocity        → WheelRail4.wheel[i].bogieVelocity    [m/s, downward +]
    Vehicle.wheel[i].bogieDisplacement    → WheelRail4.wheel[i].bogieDisplacement [m, downward +]
    Vehicle.wheel[i].staticLoad           → WheelRail4.wheel[i].staticLoad       [N]

  Each wheel's suspension force and bogie velocity form a force × velocity power bond (the
  primary suspension is the port between the two FMUs), for libcosim's ECCO algorithm to choose
  its step by. A bond is the `powerBond` attribute on the two VariableConnections that form it,
  each Variable with its causality: the velocity connection first, then the force connection,
  so that ECCO compares WheelRail4.bogieVelocity × WheelRail4.suspensionForce with
  Vehicle.suspensionForce × Vehicle.bogieVelocity. The same ports are declared as
  LinearMechanicalPort variable groups (Force + LinearVelocity) in WheelRail4_OspModelDescription.xml
  and Vehicle_OspModelDescription.xml beside this file. (A powerBond on a VariableGroupConnection
  loses the causalities in libcosim 0.11 and fails with "bad optional access".)

  libcosim 0.11.2 (libcosimpy 0.0.6) loads a configuration with at most one power bond: its
  check that bond names are unique runs inside the loop that adds the bonds, so the second bond
  always fails ("The number of powerbonds (1) is not equal to the number of unique power bond
  names (4)"), whatever the algorithm. examples/cosim.py therefore runs the fixed-step algorithm
  from a copy of this file without the powerBond attributes, and builds ECCO through
  libcosimpy's API from this file's simulators, connections, bonds and EccoConfiguration.

  The sources are relative to this file: the FMUs where the README's build command (cargo run
  of the package fmu-build, release profile) leaves them, target/fmu/. examples/cosim.py does
  not run this file in place: for each run it writes a copy into a temporary directory (or its
  run-dir option), with the FMUs copied beside it (WheelRail4.fmu as the host's copy that
  declares the Enumeration parameters it sets as Integer: libcosim 0.11 drops Enumerations),
  BaseStepSize, Algorithm and EccoConfiguration from its options, the run's parameters as
  InitialValues, and the two OspModelDescription files named after each FMU's modelName, where
  libcosim looks for them.

  Times in seconds. The default here is the fixed-step (Jacobi) master at 0.1 ms, the FMUs' own
  solver.timeStep; no InitialValues: every parameter and unconnected input at its FMU default.
-->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.0001</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <!--
          WheelRail4's own extrapolation of its bogie inputs (SPEC §10; the FMI layer's Boolean
          parameter coupling.extrapolateInputs, false by default): inside each communication step
          the bogie points above the wheels move from the motion set at its start as the bogie
          frames (vehicle.bogieMass, vehicle.bogiePitchInertia, vehicle.wheelbase: Vehicle's
          defaults) would under the wheels' own suspension forces, instead of being held. It needs
          nothing from the host, so libcosim's fixed step gets it: with Vehicle's coupling below,
          the contact forces stay within 0.8 % of Q rms of the monolithic run at H = 2 ms, 1.2 % at
          5 ms, 1.5 % at 10 ms (docs/cosimulation.md). examples/cosim.py writes the run's value
          (its input-extrapolation option) over this one.
        -->
        <Simulator name="WheelRail4" source="../../target/fmu/WheelRail4.fmu">
            <InitialValues>
                <InitialValue variable="coupling.extrapolateInputs"><Boolean value="true"/></InitialValue>
            </InitialValues>
        </Simulator>
        <!--
          Vehicle's interface Jacobian (SPEC §10): inside each communication step its bogie frames
          feel P = P_n + k_c (z_b - z_b,n) + c_c (v_b - v_b,n) instead of the held suspension force
          P_n, anchored at the bogie motion of the previous communication point (right for Jacobi
          masters: libcosim's fixed step). k_c, c_c are WheelRail4's directional derivatives
          d wheel[i].suspensionForce / d wheel[i].bogieDisplacement and / d wheel[i].bogieVelocity,
          the track's primary suspension k_r = 2.21e6 N/m, c_r = 165.96e3 N s/m; with them the
          coach stays stable up to H = 10 ms (0 for every one: plain Jacobi, unstable from 2 ms).
          examples/cosim.py does not use these numbers: it reads k_c, c_c from WheelRail4.fmu
          (fmi2GetDirectionalDerivative with the run's settings) and writes them into its copy.
        -->
        <Simulator name="Vehicle" source="../../target/fmu/Vehicle.fmu">
            <InitialValues>
                <InitialValue variable="wheel[1].couplingStiffness"><Real value="2.21e6"/></InitialValue>
                <InitialValue variable="wheel[1].couplingDamping"><Real value="165.96e3"/></InitialValue>
                <InitialValue variable="wheel[2].couplingStiffness"><Real value="2.21e6"/></InitialValue>
                <InitialValue variable="wheel[2].couplingDamping"><Real value="165.96e3"/></InitialValue>
                <InitialValue variable="wheel[3].couplingStiffness"><Real value="2.21e6"/></InitialValue>
                <InitialValue variable="wheel[3].couplingDamping"><Real value="165.96e3"/></InitialValue>
                <InitialValue variable="wheel[4].couplingStiffness"><Real value="2.21e6"/></InitialValue>
                <InitialValue variable="wheel[4].couplingDamping"><Real value="165.96e3"/></InitialValue>
            </InitialValues>
        </Simulator>
    </Simulators>
    <Connections>
        <!-- wheel 1 -->
        <VariableConnection powerBond="wheel[1].primarySuspension">
            <Variable simulator="Vehicle" name="wheel[1].bogieVelocity" causality="output"/>
            <Variable simulator="WheelRail4" name="wheel[1].bogieVelocity" causality="input"/>
        </VariableConnection>
        <VariableConnection powerBond="wheel[1].primarySuspension">
            <Variable simulator="WheelRail4" name="wheel[1].suspensionForce" causality="output"/>
            <Variable simulator="Vehicle" name="wheel[1].suspensionForce" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Vehicle" name="wheel[1].bogieDisplacement" causality="output"/>
            <Variable simulator="WheelRail4" name="wheel[1].bogieDisplacement" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Vehicle" name="wheel[1].staticLoad" causality="output"/>
            <Variable simulator="WheelRail4" name="wheel[1].staticLoad" causality="input"/>
        </VariableConnection>
        <!-- wheel 2 -->
        <VariableConnection powerBond="wheel[2].primarySuspension">
            <Variable simulator="Vehicle" name="wheel[2].bogieVelocity" causality="output"/>
            <Variable simulator="WheelRail4" name="wheel[2].bogieVelocity" causality="input"/>
        </VariableConnection>
        <VariableConnection powerBond="wheel[2].primarySuspension">
            <Variable simulator="WheelRail4" name="wheel[2].suspensionForce" causality="output"/>
            <Variable simulator="Vehicle" name="wheel[2].suspensionForce" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Vehicle" name="wheel[2].bogieDisplacement" causality="output"/>
            <Variable simulator="WheelRail4" name="wheel[2].bogieDisplacement" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Vehicle" name="wheel[2].staticLoad" causality="output"/>
            <Variable simulator="WheelRail4" name="wheel[2].staticLoad" causality="input"/>
        </VariableConnection>
        <!-- wheel 3 -->
        <VariableConnection powerBond="wheel[3].primarySuspension">
            <Variable simulator="Vehicle" name="wheel[3].bogieVelocity" causality="output"/>
            <Variable simulator="WheelRail4" name="wheel[3].bogieVelocity" causality="input"/>
        </VariableConnection>
        <VariableConnection powerBond="wheel[3].primarySuspension">
            <Variable simulator="WheelRail4" name="wheel[3].suspensionForce" causality="output"/>
            <Variable simulator="Vehicle" name="wheel[3].suspensionForce" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Vehicle" name="wheel[3].bogieDisplacement" causality="output"/>
            <Variable simulator="WheelRail4" name="wheel[3].bogieDisplacement" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Vehicle" name="wheel[3].staticLoad" causality="output"/>
            <Variable simulator="WheelRail4" name="wheel[3].staticLoad" causality="input"/>
        </VariableConnection>
        <!-- wheel 4 -->
        <VariableConnection powerBond="wheel[4].primarySuspension">
            <Variable simulator="Vehicle" name="wheel[4].bogieVelocity" causality="output"/>
            <Variable simulator="WheelRail4" name="wheel[4].bogieVelocity" causality="input"/>
        </VariableConnection>
        <VariableConnection powerBond="wheel[4].primarySuspension">
            <Variable simulator="WheelRail4" name="wheel[4].suspensionForce" causality="output"/>
            <Variable simulator="Vehicle" name="wheel[4].suspensionForce" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Vehicle" name="wheel[4].bogieDisplacement" causality="output"/>
            <Variable simulator="WheelRail4" name="wheel[4].bogieDisplacement" causality="input"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="Vehicle" name="wheel[4].staticLoad" causality="output"/>
            <Variable simulator="WheelRail4" name="wheel[4].staticLoad" causality="input"/>
        </VariableConnection>
    </Connections>
    <!--
      ECCO (Algorithm ecco): StepSize is the first communication step; the step then follows the
      energy residual of the four bonds, |P_A v_A - P_B v_B| × step [J], between MinimumStepSize
      (the FMUs' 0.1 ms solver step: shorter steps only make the FMUs take shorter internal
      steps) and MaximumStepSize. P carries the static wheel load Q = 61 kN, so the residual is
      mostly Q times the velocity change over a step, ≈ Q |a_bogie| H² ≈ 6e-4 J for 1 m/s² at
      H = 0.1 ms and 6e-2 J at 1 ms; AbsoluteTolerance 1e-2 J lets the step grow to about 1 ms
      where the bogies move smoothly and holds it short at the flat's impacts. Not calibrated
      against the FMUs yet.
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
