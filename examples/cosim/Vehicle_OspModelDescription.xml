<?xml version="1.0" encoding="utf-8"?>
<!--
  OSP model description of Vehicle.fmu (libcosim reads it as
  <modelName>_OspModelDescription.xml, next to the FMU or next to OspSystemStructure.xml): the
  four primary suspensions as linear mechanical ports, each a Force and a LinearVelocity, the
  two halves of a force × velocity power bond. Here the force is the input (it drives the bogie
  frames) and the velocity the output. Sign convention (both FMUs): vertical, positive downward;
  the suspension force P_i is the force of load and primary suspension on wheel i (static wheel
  load included), the velocity the bogie point above wheel i. P_i × v_i [W] is the power of that
  force on the bogie point's motion as each FMU sees it; ECCO compares the two FMUs' products.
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
        <LinearMechanicalPort name="wheel[1].primarySuspension">
            <Force name="wheel[1].suspensionForce">
                <Variable ref="wheel[1].suspensionForce" unit="N"/>
            </Force>
            <LinearVelocity name="wheel[1].bogieVelocity">
                <Variable ref="wheel[1].bogieVelocity" unit="m/s"/>
            </LinearVelocity>
        </LinearMechanicalPort>
        <LinearMechanicalPort name="wheel[2].primarySuspension">
            <Force name="wheel[2].suspensionForce">
                <Variable ref="wheel[2].suspensionForce" unit="N"/>
            </Force>
            <LinearVelocity name="wheel[2].bogieVelocity">
                <Variable ref="wheel[2].bogieVelocity" unit="m/s"/>
            </LinearVelocity>
        </LinearMechanicalPort>
        <LinearMechanicalPort name="wheel[3].primarySuspension">
            <Force name="wheel[3].suspensionForce">
                <Variable ref="wheel[3].suspensionForce" unit="N"/>
            </Force>
            <LinearVelocity name="wheel[3].bogieVelocity">
                <Variable ref="wheel[3].bogieVelocity" unit="m/s"/>
            </LinearVelocity>
        </LinearMechanicalPort>
        <LinearMechanicalPort name="wheel[4].primarySuspension">
            <Force name="wheel[4].suspensionForce">
                <Variable ref="wheel[4].suspensionForce" unit="N"/>
            </Force>
            <LinearVelocity name="wheel[4].bogieVelocity">
                <Variable ref="wheel[4].bogieVelocity" unit="m/s"/>
            </LinearVelocity>
        </LinearMechanicalPort>
    </VariableGroups>
</OspModelDescription>
