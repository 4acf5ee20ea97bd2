<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variables table src/fmus/wheelrail4.rs by fmu-build; do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="WheelRail4"
  guid="{7f869907-2221-42c2-6674-6b8a2b52ae74}"
  description="4 wheels on one rail: each on its primary suspension with its own Hertz contact and flat, coupled through the UIC 54 rail on discrete pad-block-ballast supports, the contacts solved together every Newmark step"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="wheelrail fmu-build 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation modelIdentifier="WheelRail4" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="kg/m"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="m4"><BaseUnit m="4"/></Unit>
    <Unit name="N.m2"><BaseUnit kg="1" m="3" s="-2"/></Unit>
    <!-- N/m1.5 = kg.m^-0.5.s^-2: no integer BaseUnit exists, so none is declared -->
    <Unit name="N/m1.5"/>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="TrackModel">
      <Enumeration>
        <Item name="discrete" value="1" description="finite-element rail on discrete supports"/>
        <Item name="continuous" value="2" description="infinite Euler beam on continuous layers (analytical)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="BeamTheory">
      <Enumeration>
        <Item name="euler" value="1" description="Euler-Bernoulli beam"/>
        <Item name="timoshenko" value="2" description="Timoshenko beam (shear and rotary inertia)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FlatShape">
      <Enumeration>
        <Item name="rounded" value="1" description="rounded flat d/2 (1 - cos 2 pi u / l)"/>
        <Item name="new" value="2" description="new flat: straight chord of length l"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FlatInput">
      <Enumeration>
        <Item name="profile" value="1" description="the flat&apos;s profile in the Hertz spring"/>
        <Item name="trajectory" value="2" description="wheel-centre trajectory over the flat on a rigid rail"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="IrregularitySpectrum">
      <Enumeration>
        <Item name="none" value="1" description="no track irregularity (perfect rail)"/>
        <Item name="germanLow" value="2" description="German low interference spectrum"/>
        <Item name="germanHigh" value="3" description="German high interference spectrum"/>
        <Item name="fra" value="4" description="US FRA spectrum of class irregularity.fraClass"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TrackSupport">
      <Enumeration>
        <Item name="discrete" value="1" description="a block (bi-block&apos;s block, monoblock&apos;s half sleeper) under each rail seat"/>
        <Item name="slab" value="2" description="a slab: a beam under the rail on a bearing at each rail seat"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="VehicleModel">
      <Enumeration>
        <Item name="none" value="1" description="no vehicle: the bogie-side inputs drive the primary suspensions"/>
        <Item name="car" value="2" description="the half coach (car body, two bogie frames) on the four wheels"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, with the reason (always logged)"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logCalls" description="Every fmi2 call, with its arguments"/>
    <Category name="logEvents" description="State-machine transitions, loss and recovery of each wheel&apos;s contact"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.02" stepSize="0.0001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="wheel.mass" valueReference="1" description="Unsprung wheel mass m_w [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="311"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="wheel.radius" valueReference="2" description="Wheel rolling radius R_w [m]; sets the flat&apos;s recurrence 2 pi R_w. Changing it does not change contact.hertzConstant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.39"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="suspension.stiffness" valueReference="3" description="Primary suspension stiffness k_r [N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="2210000"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="suspension.damping" valueReference="4" description="Primary suspension damping c_r [N.s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="165960"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="rail.massPerLength" valueReference="5" description="Rail mass per length m (UIC 54) [kg/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="0" start="54.4"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="rail.youngsModulus" valueReference="6" description="Rail Young&apos;s modulus E [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="2.1e11"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="rail.poissonRatio" valueReference="7" description="Rail Poisson&apos;s ratio nu [1] (Timoshenko shear modulus G = E/(2(1+nu)))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1" max="0.5" start="0.3"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="rail.secondMomentOfArea" valueReference="8" description="Rail second moment of area, vertical bending, I [m4]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4" min="0" start="2.346e-5"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="pad.stiffness" valueReference="9" description="Rail pad stiffness k_p [N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="1.152e8"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="pad.damping" valueReference="10" description="Rail pad damping c_p [N.s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="9000"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="block.mass" valueReference="11" description="Concrete block mass m_b (one block of the bi-block sleeper) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="94.8"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="ballast.stiffness" valueReference="12" description="Under-block layer stiffness k_b per rail seat [N/m] (slab track: the bearing under the slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="1.758e7"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="ballast.damping" valueReference="13" description="Under-block layer damping c_b per rail seat [N.s/m] (slab track: the bearing under the slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="8000"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="ballast.mass" valueReference="39" description="Ballast mass under each rail seat m_bl [kg], on the subgrade (0 = no such layer: the ballast layer stands on the ground)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="ballast.shearStiffness" valueReference="40" description="Shear stiffness k_w between neighbouring ballast masses [N/m] (with ballast.mass &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="ballast.shearDamping" valueReference="41" description="Shear damping c_w between neighbouring ballast masses [N.s/m] (with ballast.mass &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="subgrade.stiffness" valueReference="42" description="Subgrade stiffness k_f under each ballast mass [N/m] (&gt; 0 with ballast.mass &gt; 0; unused without)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="subgrade.damping" valueReference="43" description="Subgrade damping c_f under each ballast mass [N.s/m] (with ballast.mass &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="track.support" valueReference="44" description="What the rail pads sit on: 1 a block per rail seat, 2 a slab (a beam under the rail on a bearing per rail seat)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TrackSupport" start="1"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="slab.massPerLength" valueReference="45" description="Slab mass per length under one rail m&apos;_s [kg/m] (track.support = slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="0" start="1050"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="slab.bendingStiffness" valueReference="46" description="Slab bending stiffness under one rail E_s I_s [N.m2] (track.support = slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" min="0" start="1.071e8"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="slab.length" valueReference="47" description="Length of one slab [m], a whole number of bays, free joints at bay boundaries (0 = continuous; moving contacts need 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="track.supportSpacing" valueReference="14" description="Support (sleeper) spacing a [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="5" start="0.6"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="track.supportCount" valueReference="15" description="Number of supports N of the track proper, where the wheel runs; track.absorbingBays more are added beyond each end, and the rail is (N + 2 absorbingBays) a long with half a bay beyond each end support [1]" causality="parameter" variability="fixed" initial="exact">
      <Integer min="4" max="2000" start="44"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="track.elementsPerBay" valueReference="16" description="Rail beam elements per bay; even, so each support sits on a node [1]" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="64" start="4"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="track.absorbingBays" valueReference="32" description="Absorbing supports added beyond each end, with damping ramping up so waves leaving the track do not come back to the wheel; 0 = plain free ends [1]" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="200" start="12"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="contact.hertzConstant" valueReference="17" description="Hertz constant k_H in F = k_H delta^1.5 [N/m1.5]; default from Hertz theory for R_w = 0.39 m on a 0.30 m rail head, not recomputed when wheel.radius changes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m1.5" min="0" max="1e14" start="9e10"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="contact.position" valueReference="18" description="Contact point in the central bay as a fraction of the bay from its support: 0 above a support, 0.5 mid-span [1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="flat.length" valueReference="20" description="Flat length l along the tread [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.025"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="flat.startDistance" valueReference="21" description="Rolled distance s0 at which the flat&apos;s leading edge first reaches the contact [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="solver.timeStep" valueReference="22" description="Largest internal Newmark time step dt [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-8" max="0.01" start="1e-4"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="solver.newmarkGamma" valueReference="23" description="Newmark gamma [1] (1/2: no numerical damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="solver.newmarkBeta" valueReference="24" description="Newmark beta [1] (1/4 with gamma 1/2: average acceleration)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.25" max="0.5" start="0.25"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="rail.density" valueReference="25" description="Rail steel density [kg/m3] (Timoshenko shear area A = massPerLength / density)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="7850"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="rail.shearFactor" valueReference="26" description="Timoshenko shear factor kappa [1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.4"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="rail.beam" valueReference="27" description="Rail beam theory: 1 Euler-Bernoulli, 2 Timoshenko" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="BeamTheory" start="1"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="track.model" valueReference="28" description="Track model: 1 discrete FE, 2 continuous analytical" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TrackModel" start="1"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="contact.moving" valueReference="29" description="Whether the contact point travels along the rail at the wheel&apos;s speed (endless track)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="flat.shape" valueReference="30" description="Flat shape: 1 rounded, 2 new (chord; flat.depth unused)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FlatShape" start="1"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="flat.input" valueReference="31" description="How the flat enters the contact: 1 profile, 2 wheel-centre trajectory" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FlatInput" start="1"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="irregularity.spectrum" valueReference="33" description="Spectrum of the random vertical track irregularity, one-sided in m2/(rad/m): 1 none, 2 German low interference, 3 German high interference, 4 US FRA class irregularity.fraClass" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="IrregularitySpectrum" start="1"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="irregularity.fraClass" valueReference="34" description="US FRA track class of the irregularity spectrum, 1 (worst) to 6 (best) [1]; used when irregularity.spectrum = fra" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="6"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="irregularity.seed" valueReference="35" description="Seed of the irregularity&apos;s random phases, any Integer [1]; the same seed gives the same rail bit for bit" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="irregularity.minWavelength" valueReference="36" description="Shortest wavelength of the track irregularity lambda_min [m]; below irregularity.maxWavelength" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="1"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="irregularity.maxWavelength" valueReference="37" description="Longest wavelength of the track irregularity lambda_max [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="120"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="irregularity.scale" valueReference="38" description="Factor on the track irregularity&apos;s amplitude [1] (variance times its square; 0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="speed" valueReference="100" description="Train speed v [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="0" max="150" start="18"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="distance" valueReference="209" description="Rolled distance s [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="groundForce" valueReference="211" description="Total force the track passes into the ground: every rail seat&apos;s lowest layer, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="wheel[1].offset" valueReference="1050" description="Distance of wheel 1 behind wheel 1 along the direction of travel [m] (wheel 1: 0; increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="wheel[1].flat.depth" valueReference="1019" description="Rounded flat depth d of wheel 1 [m] (0 = a round wheel); its flat reaches its contact at its own rolled distance flat.startDistance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2e-4"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="wheel[1].staticLoad" valueReference="1101" description="Static load Q of wheel 1 on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="wheel[1].bogieDisplacement" valueReference="1102" description="Vertical displacement z_b of the bogie point above wheel 1, downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="wheel[1].bogieVelocity" valueReference="1103" description="Vertical velocity of the bogie point above wheel 1, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="wheel[1].railIrregularity" valueReference="1104" description="External irregularity r at wheel 1&apos;s contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="wheel[1].contactForce" valueReference="1200" description="Vertical contact force F_c of wheel 1, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="wheel[1].wheelDisplacement" valueReference="1201" description="Displacement z_w of wheel 1, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="wheel[1].railDisplacement" valueReference="1202" description="Rail displacement under wheel 1, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="wheel[1].contactDeflection" valueReference="1203" description="Hertz deflection delta of wheel 1, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="wheel[1].wheelVelocity" valueReference="1204" description="Vertical velocity of wheel 1, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="wheel[1].suspensionForce" valueReference="1205" description="Force P of static load and primary suspension on wheel 1, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="wheel[1].irregularity" valueReference="1208" description="Irregularity seen at wheel 1&apos;s contact now: its flat plus its railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="wheel[1].contactLost" valueReference="1210" description="True while wheel 1 is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="wheel[2].offset" valueReference="2050" description="Distance of wheel 2 behind wheel 1 along the direction of travel [m] (wheel 1: 0; increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2.5"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="wheel[2].flat.depth" valueReference="2019" description="Rounded flat depth d of wheel 2 [m] (0 = a round wheel); its flat reaches its contact at its own rolled distance flat.startDistance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="wheel[2].staticLoad" valueReference="2101" description="Static load Q of wheel 2 on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="wheel[2].bogieDisplacement" valueReference="2102" description="Vertical displacement z_b of the bogie point above wheel 2, downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="wheel[2].bogieVelocity" valueReference="2103" description="Vertical velocity of the bogie point above wheel 2, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="wheel[2].railIrregularity" valueReference="2104" description="External irregularity r at wheel 2&apos;s contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="wheel[2].contactForce" valueReference="2200" description="Vertical contact force F_c of wheel 2, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="wheel[2].wheelDisplacement" valueReference="2201" description="Displacement z_w of wheel 2, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="wheel[2].railDisplacement" valueReference="2202" description="Rail displacement under wheel 2, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="wheel[2].contactDeflection" valueReference="2203" description="Hertz deflection delta of wheel 2, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="wheel[2].wheelVelocity" valueReference="2204" description="Vertical velocity of wheel 2, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="wheel[2].suspensionForce" valueReference="2205" description="Force P of static load and primary suspension on wheel 2, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="wheel[2].irregularity" valueReference="2208" description="Irregularity seen at wheel 2&apos;s contact now: its flat plus its railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="wheel[2].contactLost" valueReference="2210" description="True while wheel 2 is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="wheel[3].offset" valueReference="3050" description="Distance of wheel 3 behind wheel 1 along the direction of travel [m] (wheel 1: 0; increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="19"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="wheel[3].flat.depth" valueReference="3019" description="Rounded flat depth d of wheel 3 [m] (0 = a round wheel); its flat reaches its contact at its own rolled distance flat.startDistance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="wheel[3].staticLoad" valueReference="3101" description="Static load Q of wheel 3 on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="wheel[3].bogieDisplacement" valueReference="3102" description="Vertical displacement z_b of the bogie point above wheel 3, downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="wheel[3].bogieVelocity" valueReference="3103" description="Vertical velocity of the bogie point above wheel 3, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="wheel[3].railIrregularity" valueReference="3104" description="External irregularity r at wheel 3&apos;s contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="wheel[3].contactForce" valueReference="3200" description="Vertical contact force F_c of wheel 3, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="wheel[3].wheelDisplacement" valueReference="3201" description="Displacement z_w of wheel 3, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="wheel[3].railDisplacement" valueReference="3202" description="Rail displacement under wheel 3, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="wheel[3].contactDeflection" valueReference="3203" description="Hertz deflection delta of wheel 3, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="wheel[3].wheelVelocity" valueReference="3204" description="Vertical velocity of wheel 3, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="wheel[3].suspensionForce" valueReference="3205" description="Force P of static load and primary suspension on wheel 3, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="wheel[3].irregularity" valueReference="3208" description="Irregularity seen at wheel 3&apos;s contact now: its flat plus its railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="wheel[3].contactLost" valueReference="3210" description="True while wheel 3 is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="wheel[4].offset" valueReference="4050" description="Distance of wheel 4 behind wheel 1 along the direction of travel [m] (wheel 1: 0; increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="21.5"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="wheel[4].flat.depth" valueReference="4019" description="Rounded flat depth d of wheel 4 [m] (0 = a round wheel); its flat reaches its contact at its own rolled distance flat.startDistance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="wheel[4].staticLoad" valueReference="4101" description="Static load Q of wheel 4 on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="wheel[4].bogieDisplacement" valueReference="4102" description="Vertical displacement z_b of the bogie point above wheel 4, downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="wheel[4].bogieVelocity" valueReference="4103" description="Vertical velocity of the bogie point above wheel 4, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="wheel[4].railIrregularity" valueReference="4104" description="External irregularity r at wheel 4&apos;s contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="wheel[4].contactForce" valueReference="4200" description="Vertical contact force F_c of wheel 4, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="wheel[4].wheelDisplacement" valueReference="4201" description="Displacement z_w of wheel 4, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="wheel[4].railDisplacement" valueReference="4202" description="Rail displacement under wheel 4, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="wheel[4].contactDeflection" valueReference="4203" description="Hertz deflection delta of wheel 4, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="wheel[4].wheelVelocity" valueReference="4204" description="Vertical velocity of wheel 4, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="wheel[4].suspensionForce" valueReference="4205" description="Force P of static load and primary suspension on wheel 4, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="wheel[4].irregularity" valueReference="4208" description="Irregularity seen at wheel 4&apos;s contact now: its flat plus its railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="wheel[4].contactLost" valueReference="4210" description="True while wheel 4 is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="vehicle.model" valueReference="60" description="Vehicle above the wheels: 1 none (the wheel[i].bogie* and wheel[i].staticLoad inputs drive the suspensions), 2 car (the half coach of vehicle.* on the four wheels, integrated with the track; the static loads come from its statics and those inputs are ignored)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="VehicleModel" start="1"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="vehicle.carBodyMass" valueReference="61" description="Car body mass m_c, the half on this rail [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="20881"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="vehicle.carBodyPitchInertia" valueReference="62" description="Car body pitch moment of inertia about its centre J_c, the half on this rail [kg.m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="1000000"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="vehicle.bogieMass" valueReference="63" description="Bogie frame mass m_b, each bogie, the half on this rail [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1400"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="vehicle.bogiePitchInertia" valueReference="64" description="Bogie frame pitch moment of inertia about its centre J_b, each bogie, the half on this rail [kg.m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="1400"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="vehicle.secondaryStiffness" valueReference="65" description="Secondary suspension stiffness k_s between each bogie centre and the car body, the half on this rail [N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="410000"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="vehicle.secondaryDamping" valueReference="66" description="Secondary suspension damping c_s, each bogie, the half on this rail [N.s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="26000"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="vehicle.bogieSpacing" valueReference="67" description="Distance L between the bogie centres [m]; the wheels sit at offsets 0, b, L, L + b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="19"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="vehicle.wheelbase" valueReference="68" description="Bogie wheelbase b, distance between a bogie&apos;s two wheels [m]; less than vehicle.bogieSpacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2.5"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="vehicle.gravity" valueReference="69" description="Gravitational acceleration g [m/s2]: the static wheel loads are g (m_w + m_b/2 + m_c/4) for the symmetric coach" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.81"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="carBody.displacement" valueReference="220" description="Car body centre displacement from static equilibrium, downward positive [m] (0 without a car)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="carBody.acceleration" valueReference="221" description="Car body centre vertical acceleration, downward positive [m/s2] (0 without a car)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="carBody.pitch" valueReference="222" description="Car body pitch from static equilibrium, positive when the rear goes down [rad] (0 without a car)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="bogie[1].displacement" valueReference="230" description="Bounce of bogie 1&apos;s frame centre (wheels 1 and 2) from static equilibrium, downward positive [m] (0 without a car)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="bogie[1].pitch" valueReference="231" description="Pitch of bogie 1&apos;s frame, positive when the rear goes down [rad] (0 without a car)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="bogie[2].displacement" valueReference="232" description="Bounce of bogie 2&apos;s frame centre (wheels 3 and 4) from static equilibrium, downward positive [m] (0 without a car)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="bogie[2].pitch" valueReference="233" description="Pitch of bogie 2&apos;s frame, positive when the rear goes down [rad] (0 without a car)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="coupling.extrapolateInputs" valueReference="90" description="Extrapolate the bogie inputs through each communication step (vehicle.model = 1 none; co-simulation with Vehicle.fmu): inside the step the bogie point above wheel i starts from wheel[i].bogieDisplacement and wheel[i].bogieVelocity as set and moves as the bogie frames of vehicle.bogieMass, vehicle.bogiePitchInertia and vehicle.wheelbase would under the wheels&apos; own suspension forces (their accelerance, integrated with every internal step), instead of being held; the outputs stay those at the inputs as set. false: held (FMI&apos;s default)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies="52 53 54 66 80 94" dependenciesKind="dependent fixed fixed fixed fixed fixed"/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies="52 66 67 68 80 94" dependenciesKind="fixed dependent fixed fixed fixed fixed"/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies="52 66 80 81 82 94" dependenciesKind="fixed fixed dependent fixed fixed fixed"/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies="52 66 80 94 95 96" dependenciesKind="fixed fixed fixed dependent fixed fixed"/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
