<?xml version="1.0" encoding="utf-8"?>
<!--
  OSP model description of WheelsetTrack.fmu (libcosim reads it as <modelName>_OspModelDescription.xml,
  next to the FMU or next to OspSystemStructure.xml): the eight primary suspensions as linear
  mechanical ports, each a Force and a LinearVelocity, the two halves of a force × velocity
  power bond. Here the force is the output (the wheelset model computes it from the wheel's motion and the bogie point's) and the velocity the input. Sign convention (both FMUs): vertical, positive downward; the suspension
  force is the force of load and primary suspension on the wheel (static wheel load included),
  the velocity the bogie point above it (at ±suspension.lateralSemiSpacing). As
  ../WheelRail4_OspModelDescription.xml for the half coach.
-->
<OspModelDescription xmlns="http://opensimulationplatform.com/MSMI/OSPModelDescription" version="0.1">
    <UnitDefinitions>
        <Unit name="N">
            <BaseUnit kg="1" m="1" s="-2"/>
        </Unit>
        <Unit name="m/s">
            <BaseUnit m="1" s="-1"/>
        </Unit>
    </UnitDefinitions>
    <VariableGroups>
        <LinearMechanicalPort name="wheelset[1].left.primarySuspension">
            <Force name="wheelset[1].left.suspensionForce">
                <Variable ref="wheelset[1].left.suspensionForce" unit="N"/>
            </Force>
            <LinearVelocity name="wheelset[1].left.bogieVelocity">
                <Variable ref="wheelset[1].left.bogieVelocity" unit="m/s"/>
            </LinearVelocity>
        </LinearMechanicalPort>
        <LinearMechanicalPort name="wheelset[1].right.primarySuspension">
            <Force name="wheelset[1].right.suspensionForce">
                <Variable ref="wheelset[1].right.suspensionForce" unit="N"/>
            </Force>
            <LinearVelocity name="wheelset[1].right.bogieVelocity">
                <Variable ref="wheelset[1].right.bogieVelocity" unit="m/s"/>
            </LinearVelocity>
        </LinearMechanicalPort>
        <LinearMechanicalPort name="wheelset[2].left.primarySuspension">
            <Force name="wheelset[2].left.suspensionForce">
                <Variable ref="wheelset[2].left.suspensionForce" unit="N"/>
            </Force>
            <LinearVelocity name="wheelset[2].left.bogieVelocity">
                <Variable ref="wheelset[2].left.bogieVelocity" unit="m/s"/>
            </LinearVelocity>
        </LinearMechanicalPort>
        <LinearMechanicalPort name="wheelset[2].right.primarySuspension">
            <Force name="wheelset[2].right.suspensionForce">
                <Variable ref="wheelset[2].right.suspensionForce" unit="N"/>
            </Force>
            <LinearVelocity name="wheelset[2].right.bogieVelocity">
                <Variable ref="wheelset[2].right.bogieVelocity" unit="m/s"/>
            </LinearVelocity>
        </LinearMechanicalPort>
        <LinearMechanicalPort name="wheelset[3].left.primarySuspension">
            <Force name="wheelset[3].left.suspensionForce">
                <Variable ref="wheelset[3].left.suspensionForce" unit="N"/>
            </Force>
            <LinearVelocity name="wheelset[3].left.bogieVelocity">
                <Variable ref="wheelset[3].left.bogieVelocity" unit="m/s"/>
            </LinearVelocity>
        </LinearMechanicalPort>
        <LinearMechanicalPort name="wheelset[3].right.primarySuspension">
            <Force name="wheelset[3].right.suspensionForce">
                <Variable ref="wheelset[3].right.suspensionForce" unit="N"/>
            </Force>
            <LinearVelocity name="wheelset[3].right.bogieVelocity">
                <Variable ref="wheelset[3].right.bogieVelocity" unit="m/s"/>
            </LinearVelocity>
        </LinearMechanicalPort>
        <LinearMechanicalPort name="wheelset[4].left.primarySuspension">
            <Force name="wheelset[4].left.suspensionForce">
                <Variable ref="wheelset[4].left.suspensionForce" unit="N"/>
            </Force>
            <LinearVelocity name="wheelset[4].left.bogieVelocity">
                <Variable ref="wheelset[4].left.bogieVelocity" unit="m/s"/>
            </LinearVelocity>
        </LinearMechanicalPort>
        <LinearMechanicalPort name="wheelset[4].right.primarySuspension">
            <Force name="wheelset[4].right.suspensionForce">
                <Variable ref="wheelset[4].right.suspensionForce" unit="N"/>
            </Force>
            <LinearVelocity name="wheelset[4].right.bogieVelocity">
                <Variable ref="wheelset[4].right.bogieVelocity" unit="m/s"/>
            </LinearVelocity>
        </LinearMechanicalPort>
    </VariableGroups>
</OspModelDescription>
